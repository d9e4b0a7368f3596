// `chanfrac design WELLS.csv`: τ-band design for every well of a well file (DESIGN.md §7).
// Per well: σ, E, λ, τ*, K(τ*), the band where K ≥ f K*, the recommended τ (rule printed), stability
// indicators, pumped τ against the band, pulse times, warnings; then the wells that were rejected.
// Exit codes: 0 all wells designed; 1 some wells rejected; 2 bad input (no well designed, bad options,
// missing or unreadable table, bad header).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "campaign/table_check.hpp"
#include "cli/json.hpp"
#include "cli/table_path.hpp"
#include "commands.hpp"
#include "design/design.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"
#include "surrogate/interpolator.hpp"
#include "surrogate/table_io.hpp"
#include "wells/wells.hpp"

namespace chanfrac::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* make_table_hint =
    "make one with `chanfrac campaign run data/plans/default.toml` "
    "or pass --table FILE (or set CHANFRAC_TABLE)";

struct DesignOptions {
  std::string wells;
  std::string table;  ///< empty: search the default locations
  double band_fraction = 0.9;
  bool extrapolate = false;
  std::string format = "text";
};

/// A well that got no design: from the well file (bad row) or from the design itself.
struct Rejected {
  int line;
  std::string id;
  std::string message;
  std::string column;
  std::string value;
};

struct Designed {
  const wells::Well* well;
  design::Result result;
};

/// For a well whose mesh the table lacks: a companion table that holds it (plan key output_per_mesh):
/// T-<mesh>.h5 beside T.h5, or, when T is itself a per-mesh table B-<tag>.h5, B.h5 and B-<mesh>.h5. Each
/// candidate that exists is read and used only if it holds the mesh; else the --extrapolate hint.
std::string per_mesh_hint(const fs::path& table_file, const surrogate::Table& t, const std::string& mesh) {
  if (!t.axes.has_mesh(mesh) && !mesh.empty()) {
    const std::string tag = surrogate::mesh_file_tag(mesh);
    std::vector<fs::path> candidates{surrogate::sibling_table(table_file, tag)};
    const std::string stem = table_file.stem().string();
    for (const auto& catalogued : model::proppant_meshes()) {  // strip a "-<tag>" the file name ends with
      const std::string known(catalogued.label);
      const std::string suffix = "-" + surrogate::mesh_file_tag(known);
      if (stem.size() > suffix.size() && stem.ends_with(suffix)) {
        const fs::path base = table_file.parent_path() /
                              (stem.substr(0, stem.size() - suffix.size()) + table_file.extension().string());
        candidates.push_back(base);
        candidates.push_back(surrogate::sibling_table(base, tag));
      }
    }
    for (const fs::path& c : candidates) {
      std::error_code ec;
      if (c == table_file || !fs::exists(c, ec)) continue;
      try {
        if (!surrogate::read_table(c).axes.has_mesh(mesh)) continue;
      } catch (const std::exception&) {
        continue;  // not a readable table: no hint from it
      }
      return fmt::format("the table for {} is {}: run again with --table {}", mesh, c.string(), c.string());
    }
  }
  return "--extrapolate clamps to the table's edge and flags the result";
}

double um2cm(double K) { return units::um2_cm_from_m3(K); }
double mdft(double K) { return units::mD_ft_from_m3(K); }
double minutes(double s) { return s / units::minute; }

std::string pumped_text(const design::Result& r) {
  if (r.conventional) return "n/a (conventional)";
  if (!r.tau_pumped) return "not given";
  return fmt::format("{:.3f} ({})", *r.tau_pumped, *r.pumped_in_band ? "in band" : "OUTSIDE band");
}

// ---------------------------------------------------------------------------------------------------
void print_text(const fs::path& table_file, const surrogate::Table& table, const DesignOptions& o,
                const std::vector<Designed>& done, const std::vector<Rejected>& rejected) {
  fmt::print("chanfrac design: {} wells designed, {} rejected\n", done.size(), rejected.size());
  fmt::print("table: {} (generator {}, commit {}, created {})\n", table_file.string(),
             table.provenance.generator_version, table.provenance.git_commit, table.provenance.created_utc);
  fmt::print("band: K >= {} K(tau*); recommended tau rule: {}\n\n", o.band_fraction,
             design::recommendation_rule_text);
  if (!done.empty()) {
    fmt::print("{:<12} {:<12} {:>7} {:>6} {:>6} {:>7} {:>10} {:>9} {:>15} {:>7} {:>20}\n", "well", "type",
               "sig_MPa", "E_GPa", "lambda", "tau*", "K*_um2.cm", "K*_mD.ft", "band [lo, hi]", "tau_rec",
               "pumped tau");
    for (const auto& d : done) {
      const auto& r = d.result;
      const std::string band =
          fmt::format("[{:.3f}{}, {:.3f}{}]", r.band_lo, r.band_lo_at_table_edge ? "*" : "", r.band_hi,
                      r.band_hi_at_table_edge ? "*" : "");
      fmt::print(
          "{:<12} {:<12} {:>7.1f} {:>6.1f} {:>6.0f} {:>7.3f} {:>10.4g} {:>9.4g} {:>15} {:>7.3f} {:>20}\n",
          d.well->id, d.well->fracturing_type, units::MPa_from_Pa(r.conditions.stress_Pa),
          units::GPa_from_Pa(r.conditions.modulus_Pa), r.lambda, r.tau_star, um2cm(r.K_star_m3),
          mdft(r.K_star_m3), band, r.tau_recommended, pumped_text(r));
    }
    const bool clipped = std::any_of(done.begin(), done.end(), [](const Designed& d) {
      return d.result.band_lo_at_table_edge || d.result.band_hi_at_table_edge;
    });
    if (clipped) fmt::print("(* band edge clipped at the table's tau limit)\n");
  }
  for (const auto& d : done) {
    const auto& r = d.result;
    const auto& w = *d.well;
    fmt::print("\n== {} (line {}, {}{}): mesh {}, c = {:g} kg/m^2{}\n", w.id, w.line, w.fracturing_type,
               r.conventional ? ": designed at its conditions; pumped tau not applicable" : "",
               r.conditions.mesh, r.conditions.concentration_kg_m2,
               r.default_concentration ? " (default)" : "");
    fmt::print("   {:<13} {:>7} {:>9} {:>6} {:>14} {:>17}\n", "", "tau", "K_um2.cm", "K/K*", "bond failures",
               "height retention");
    auto row = [&](const char* name, const design::CurvePoint& p) {
      fmt::print("   {:<13} {:>7.3f} {:>9.4g} {:>6.3f} {:>13.1f}% {:>16.1f}%{}\n", name, p.tau, um2cm(p.k.K),
                 p.k.K / r.K_star_m3, 100.0 * p.bond_failure_fraction, 100.0 * p.height_retention,
                 p.extrapolated ? "  (extrapolated)" : "");
    };
    row("band lo", r.at_lo);
    row("tau*", r.at_star);
    row("recommended", r.at_recommended);
    row("band hi", r.at_hi);
    if (r.at_pumped) row("pumped", *r.at_pumped);
    if (r.at_pumped_period) {
      fmt::print(
          "   at the pumped period t_p + t_f = {:.2f} min: recommended t_p = {:.2f} min, t_f = {:.2f} min\n",
          minutes(r.at_pumped_period->t_tot_s), minutes(r.at_pumped_period->t_p_s),
          minutes(r.at_pumped_period->t_f_s));
    }
    if (r.schedule) {
      const auto& s = *r.schedule;
      fmt::print(
          "   pulse schedule (Eqs. 2-4) at tau = {:.3f}: r = {:.2f} mm, l = {:.2f} mm, t_p = {:.3g} s, "
          "t_f = {:.3g} s, period {:.3g} s\n",
          s.tau, units::mm_from_m(s.pillar_radius_m), units::mm_from_m(s.spacing_m), s.t_p_s, s.t_f_s,
          s.t_tot_s);
    }
    for (const auto& m : r.warnings) fmt::print("   warning: {}\n", m);
    for (const auto& m : r.notes) fmt::print("   note: {}\n", m);
  }
  if (!rejected.empty()) {
    fmt::print("\nRejected wells ({}):\n", rejected.size());
    for (const auto& x : rejected) fmt::print("  {}\n", x.message);
  }
}

// ---------------------------------------------------------------------------------------------------
std::string json_point(const design::CurvePoint& p, double K_star) {
  return fmt::format(
      "{{\"tau\": {}, \"porosity\": {}, \"channel_aperture_mm\": {}, \"K_um2_cm\": {}, \"K_mD_ft\": {}, "
      "\"K_over_K_star\": {}, \"bond_failure_fraction\": {}, \"height_retention\": {}, \"extrapolated\": "
      "{}}}",
      json_num(p.tau), json_num(p.porosity), json_num(units::mm_from_m(p.aperture_m)), json_num(um2cm(p.k.K)),
      json_num(mdft(p.k.K)), json_num(p.k.K / K_star), json_num(p.bond_failure_fraction),
      json_num(p.height_retention), p.extrapolated ? "true" : "false");
}

std::string json_list(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ", ";
    s += json_str(v[i]);
  }
  return s + "]";
}

void print_json(const fs::path& table_file, const DesignOptions& o, const std::vector<Designed>& done,
                const std::vector<Rejected>& rejected) {
  std::string out = "{\n";
  out += fmt::format("  \"table\": {},\n  \"band_fraction\": {},\n  \"recommendation_rule\": {},\n",
                     json_str(table_file.string()), json_num(o.band_fraction),
                     json_str(design::recommendation_rule_text));
  out += "  \"wells\": [";
  for (std::size_t i = 0; i < done.size(); ++i) {
    const auto& r = done[i].result;
    const auto& w = *done[i].well;
    out += i ? ",\n    {" : "\n    {";
    out += fmt::format(
        "\"id\": {}, \"line\": {}, \"type\": {}, \"mesh\": {}, \"concentration_kg_m2\": {}, "
        "\"concentration_default\": {}, \"sigma_MPa\": {}, \"E_GPa\": {}, \"lambda\": {}, \"tau_star\": {}, "
        "\"K_star_um2_cm\": {}, \"K_star_mD_ft\": {}, \"band_lo\": {}, \"band_hi\": {}, "
        "\"band_lo_clipped\": {}, \"band_hi_clipped\": {}, \"tau_recommended\": {}, \"recommendation_rule\": "
        "{}, "
        "\"extrapolated\": {}, ",
        json_str(w.id), w.line, json_str(w.fracturing_type), json_str(r.conditions.mesh),
        json_num(r.conditions.concentration_kg_m2), r.default_concentration ? "true" : "false",
        json_num(units::MPa_from_Pa(r.conditions.stress_Pa)),
        json_num(units::GPa_from_Pa(r.conditions.modulus_Pa)), json_num(r.lambda), json_num(r.tau_star),
        json_num(um2cm(r.K_star_m3)), json_num(mdft(r.K_star_m3)), json_num(r.band_lo), json_num(r.band_hi),
        r.band_lo_at_table_edge ? "true" : "false", r.band_hi_at_table_edge ? "true" : "false",
        json_num(r.tau_recommended), json_str(r.recommendation_rule), r.extrapolated ? "true" : "false");
    out +=
        fmt::format("\"at\": {{\"band_lo\": {}, \"tau_star\": {}, \"recommended\": {}, \"band_hi\": {}{}}}, ",
                    json_point(r.at_lo, r.K_star_m3), json_point(r.at_star, r.K_star_m3),
                    json_point(r.at_recommended, r.K_star_m3), json_point(r.at_hi, r.K_star_m3),
                    r.at_pumped ? ", \"pumped\": " + json_point(*r.at_pumped, r.K_star_m3) : "");
    out += fmt::format("\"tau_pumped\": {}, \"pumped_in_band\": {}, ",
                       r.tau_pumped ? json_num(*r.tau_pumped) : "null",
                       r.pumped_in_band ? (*r.pumped_in_band ? "true" : "false") : "null");
    if (r.at_pumped_period) {
      out += fmt::format(
          "\"recommended_at_pumped_period\": {{\"t_p_min\": {}, \"t_f_min\": {}, \"period_min\": {}}}, ",
          json_num(minutes(r.at_pumped_period->t_p_s)), json_num(minutes(r.at_pumped_period->t_f_s)),
          json_num(minutes(r.at_pumped_period->t_tot_s)));
    } else {
      out += "\"recommended_at_pumped_period\": null, ";
    }
    if (r.schedule) {
      const auto& s = *r.schedule;
      out += fmt::format(
          "\"schedule\": {{\"tau\": {}, \"r_over_l\": {}, \"pillar_radius_mm\": {}, \"spacing_mm\": {}, "
          "\"t_p_s\": {}, \"t_f_s\": {}, \"period_s\": {}}}, ",
          json_num(s.tau), json_num(s.r_over_l), json_num(units::mm_from_m(s.pillar_radius_m)),
          json_num(units::mm_from_m(s.spacing_m)), json_num(s.t_p_s), json_num(s.t_f_s), json_num(s.t_tot_s));
    } else {
      out += "\"schedule\": null, ";
    }
    out += "\"curve\": [";
    for (std::size_t k = 0; k < r.curve.size(); ++k) {
      const auto& p = r.curve[k];
      out += fmt::format("{}[{}, {}, {}, {}]", k ? ", " : "", json_num(p.tau), json_num(um2cm(p.k.K)),
                         json_num(p.bond_failure_fraction), json_num(p.height_retention));
    }
    out += "], \"curve_columns\": [\"tau\", \"K_um2_cm\", \"bond_failure_fraction\", \"height_retention\"], ";
    out += fmt::format("\"warnings\": {}, \"notes\": {}}}", json_list(r.warnings), json_list(r.notes));
  }
  out += done.empty() ? "],\n" : "\n  ],\n";
  out += "  \"rejected\": [";
  for (std::size_t i = 0; i < rejected.size(); ++i) {
    const auto& x = rejected[i];
    out += fmt::format("{}\n    {{\"line\": {}, \"id\": {}, \"column\": {}, \"value\": {}, \"message\": {}}}",
                       i ? "," : "", x.line, json_str(x.id), json_str(x.column), json_str(x.value),
                       json_str(x.message));
  }
  out += rejected.empty() ? "]\n}\n" : "\n  ]\n}\n";
  fmt::print("{}", out);
}

// ---------------------------------------------------------------------------------------------------
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += '"';
    q += ch;
  }
  return q + "\"";
}

std::string opt_num(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

void print_csv(const std::vector<Designed>& done, const std::vector<Rejected>& rejected) {
  fmt::print(
      "id,type,line,mesh,concentration_kg_m2,concentration_default,sigma_MPa,E_GPa,lambda,tau_star,"
      "K_star_um2_cm,K_star_mD_ft,band_lo,band_hi,band_lo_clipped,band_hi_clipped,tau_recommended,"
      "bond_failure_fraction_at_star,bond_failure_fraction_at_recommended,height_retention_at_star,"
      "height_retention_at_recommended,tau_pumped,pumped_in_band,recommended_t_p_min,recommended_t_f_min,"
      "extrapolated,warnings\n");
  for (const auto& d : done) {
    const auto& r = d.result;
    std::string warnings;
    for (const auto& m : r.warnings) {
      if (!warnings.empty()) warnings += " | ";
      warnings += m;
    }
    const auto& pp = r.at_pumped_period;
    fmt::print("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
               csv_cell(d.well->id), d.well->fracturing_type, d.well->line, r.conditions.mesh,
               r.conditions.concentration_kg_m2, r.default_concentration ? 1 : 0,
               units::MPa_from_Pa(r.conditions.stress_Pa), units::GPa_from_Pa(r.conditions.modulus_Pa),
               r.lambda, r.tau_star, um2cm(r.K_star_m3), mdft(r.K_star_m3), r.band_lo, r.band_hi,
               r.band_lo_at_table_edge ? 1 : 0, r.band_hi_at_table_edge ? 1 : 0, r.tau_recommended,
               r.at_star.bond_failure_fraction, r.at_recommended.bond_failure_fraction,
               r.at_star.height_retention, r.at_recommended.height_retention, opt_num(r.tau_pumped),
               r.pumped_in_band ? (*r.pumped_in_band ? "1" : "0") : "",
               pp ? fmt::format("{}", minutes(pp->t_p_s)) : "",
               pp ? fmt::format("{}", minutes(pp->t_f_s)) : "", r.extrapolated ? 1 : 0, csv_cell(warnings));
  }
  for (const auto& x : rejected) fmt::print(stderr, "rejected: {}\n", x.message);
}

/// The well file given as `-`.
std::string read_stdin() {
  std::string text;
  char buf[1 << 16];
  for (std::size_t got = 0; (got = std::fread(buf, 1, sizeof buf, stdin)) > 0;) text.append(buf, got);
  if (std::ferror(stdin)) throw std::runtime_error("<stdin>: cannot read the well file from standard input");
  return text;
}

// ---------------------------------------------------------------------------------------------------
void run_design(const DesignOptions& o) {
  if (!(o.band_fraction > 0.0 && o.band_fraction < 1.0)) {
    throw UserError{fmt::format("--band-fraction {} is outside the allowed range (0, 1)", o.band_fraction)};
  }
  if (o.format != "text" && o.format != "json" && o.format != "csv") {
    throw UserError{fmt::format("--format {} is not one of: text, json, csv", o.format)};
  }
  wells::WellFile file;
  try {
    file = o.wells == "-" ? wells::parse_wells(read_stdin(), "<stdin>") : wells::read_wells(o.wells);
  } catch (const std::runtime_error& e) {
    throw UserError{e.what()};
  }
  const std::string source = o.wells == "-" ? "<stdin>" : o.wells;  // the well file in messages
  const fs::path table_file = resolve_table(o.table, make_table_hint);
  std::optional<surrogate::Surrogate> s;
  try {
    s.emplace(campaign::read_checked_table(table_file));
  } catch (const std::exception& e) {
    throw UserError{fmt::format("cannot use response table (corrupt or wrong schema): {}\n{}", e.what(),
                                make_table_hint)};
  }

  std::vector<Rejected> rejected;
  for (const auto& e : file.errors) rejected.push_back({e.line, e.id, e.message, e.column, e.value});
  std::vector<Designed> done;
  design::Options opts;
  opts.band_fraction = o.band_fraction;
  opts.allow_extrapolation = o.extrapolate;
  for (const auto& w : file.wells) {
    try {
      done.push_back({&w, design::design_well(*s, w, opts)});
    } catch (const surrogate::OutOfTable& e) {
      rejected.push_back({w.line, w.id,
                          fmt::format("{}:{}: well '{}': outside the response table: {} ({})", source, w.line,
                                      w.id, e.what(), per_mesh_hint(table_file, s->table(), w.mesh)),
                          "", ""});
    } catch (const std::exception& e) {
      rejected.push_back(
          {w.line, w.id, fmt::format("{}:{}: well '{}': {}", source, w.line, w.id, e.what()), "", ""});
    }
  }
  std::sort(rejected.begin(), rejected.end(),
            [](const Rejected& a, const Rejected& b) { return a.line < b.line; });

  if (o.format == "json") {
    print_json(table_file, o, done, rejected);
  } else if (o.format == "csv") {
    print_csv(done, rejected);
  } else {
    print_text(table_file, s->table(), o, done, rejected);
  }
  if (!rejected.empty()) {
    // Count rejected wells (a bad row can carry several errors).
    std::vector<int> lines;
    for (const auto& x : rejected) {
      if (lines.empty() || lines.back() != x.line) lines.push_back(x.line);
    }
    throw UserError{
        fmt::format("{} of {} wells rejected (listed above)", lines.size(), lines.size() + done.size()),
        done.empty() ? 2 : 1};
  }
}

}  // namespace

void setup_design(CLI::App& app) {
  auto opt = std::make_shared<DesignOptions>();
  auto* sub = app.add_subcommand(
      "design", "optimal time ratio tau, tau band and recommended tau for every well of a well CSV");
  sub->add_option("WELLS", opt->wells, "well CSV (format: data/wells/README.md); - reads standard input")
      ->required();
  sub->add_option("--table", opt->table,
                  "response table (HDF5); default: $CHANFRAC_TABLE, else tables/default.h5 in the install's "
                  "share/chanfrac, else data/tables/default.h5 in the source tree");
  sub->add_option("--band-fraction", opt->band_fraction, "f: the band is where K >= f K(tau*), f in (0, 1)")
      ->default_val(0.9);
  sub->add_flag(
      "--extrapolate", opt->extrapolate,
      "clamp wells outside the table to its edge (flagged in the output) instead of rejecting them");
  sub->add_option("--format", opt->format, "output format: text, json or csv")->default_val("text");
  sub->footer(
      "Examples:\n"
      "  chanfrac design wells.csv\n"
      "  chanfrac design wells.csv --format json --band-fraction 0.85\n"
      "  chanfrac design - --format csv < wells.csv > designs.csv\n"
      "  CHANFRAC_TABLE=my.h5 chanfrac design wells.csv        (or --table my.h5)\n"
      "Well columns: data/wells/README.md (installed: share/chanfrac/wells/README.md).");
  sub->callback([opt] { run_design(*opt); });
}

}  // namespace chanfrac::cli
