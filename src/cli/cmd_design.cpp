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
#include <vector>

#include "campaign/table_check.hpp"
#include "cli/table_path.hpp"
#include "commands.hpp"
#include "design/companion_table.hpp"
#include "design/design.hpp"
#include "design/design_output.hpp"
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

using Rejected = design::RejectedWell;
using Designed = design::DesignedWell;

/// For a well whose mesh the table lacks: the companion table that holds it, else the --extrapolate hint.
std::string per_mesh_hint(const fs::path& table_file, const surrogate::Table& t, const std::string& mesh) {
  if (const auto c = design::companion_table(table_file, t, mesh)) {
    return fmt::format("the table for {} is {}: run again with --table {}", mesh, c->string(), c->string());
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
    fmt::print("{}", design::design_json({table_file.string(), o.band_fraction, done, rejected}));
  } else if (o.format == "csv") {
    fmt::print("{}", design::design_csv({table_file.string(), o.band_fraction, done, rejected}));
    for (const auto& x : rejected) fmt::print(stderr, "rejected: {}\n", x.message);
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
