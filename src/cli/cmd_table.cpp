// `chanfrac table info FILE`: what a response table holds (DESIGN.md §6) — schema, provenance, axes
// with units, per-field range over valid nodes, valid fraction and seeds. The file is read through the
// validating reader, so a bad table is reported (file + dataset/attribute + problem) with exit code 2.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "campaign/table_check.hpp"
#include "cli/json.hpp"
#include "commands.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"
#include "surrogate/table.hpp"
#include "surrogate/table_io.hpp"

namespace chanfrac::cli {

namespace {

namespace sg = chanfrac::surrogate;

struct TableInfoOptions {
  std::string file;
  std::string format = "text";
};

/// How a field is shown: SI lengths in mm, the rest as stored.
struct FieldDisplay {
  std::string units;
  double per_si;
};
FieldDisplay field_display(sg::Field f) {
  const std::string u = sg::field_units(f);
  if (u == "m") return {"mm", 1.0 / units::mm};
  return {u, 1.0};
}

struct FieldStats {
  sg::Field field;
  double min, max, spread_max;  ///< over valid nodes, display units
};

struct Summary {
  std::size_t nodes = 0, valid = 0;
  int seeds_min = 0, seeds_max = 0;
  long long seeds_total = 0;  ///< DEM runs behind the valid nodes
  std::vector<FieldStats> fields;
};

Summary summarise(const sg::Table& t) {
  Summary s;
  s.nodes = t.axes.size();
  s.seeds_min = std::numeric_limits<int>::max();
  s.seeds_max = std::numeric_limits<int>::min();
  for (std::size_t k = 0; k < s.nodes; ++k) {
    if (!t.valid[k]) continue;
    ++s.valid;
    s.seeds_min = std::min(s.seeds_min, t.seeds[k]);
    s.seeds_max = std::max(s.seeds_max, t.seeds[k]);
    s.seeds_total += t.seeds[k];
  }
  if (s.valid == 0) s.seeds_min = s.seeds_max = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < sg::field_count; ++i) {
    const auto f = static_cast<sg::Field>(i);
    const double scale = field_display(f).per_si;
    FieldStats st{f, nan, nan, nan};
    for (std::size_t k = 0; k < s.nodes; ++k) {
      if (!t.valid[k]) continue;
      const double v = t.values[i][k] * scale;
      const double sp = t.spread[i][k] * scale;
      st.min = std::isnan(st.min) ? v : std::min(st.min, v);
      st.max = std::isnan(st.max) ? v : std::max(st.max, v);
      st.spread_max = std::isnan(st.spread_max) ? sp : std::max(st.spread_max, sp);
    }
    s.fields.push_back(st);
  }
  return s;
}

/// One numeric axis in display units.
struct AxisView {
  const char* key;  ///< JSON key, unit in the name
  const char* label;
  const char* unit;
  std::vector<double> values;
};

std::vector<AxisView> numeric_axes(const sg::Axes& a) {
  const auto scaled = [](const std::vector<double>& v, double per_si) {
    std::vector<double> out;
    for (double x : v) out.push_back(x * per_si);
    return out;
  };
  return {{"concentration_kg_m2", "concentration", "kg/m^2", a.concentration_kg_m2},
          {"modulus_GPa", "modulus E", "GPa", scaled(a.modulus_Pa, 1.0 / units::GPa)},
          {"tau", "tau", "", a.tau},
          {"stress_MPa", "stress sigma", "MPa", scaled(a.stress_Pa, 1.0 / units::MPa)}};
}

std::string join(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += fmt::format("{}{:.6g}", out.empty() ? "" : ", ", x);
  return out;
}

std::string json_array(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += fmt::format("{}{}", i ? ", " : "", json_num(v[i]));
  return out + "]";
}

void print_json(const TableInfoOptions& o, const sg::Table& t, const Summary& s) {
  const sg::Axes& a = t.axes;
  const sg::Provenance& p = t.provenance;
  std::string out = "{";
  const auto field = [&out](const char* key, const std::string& value) {
    out += fmt::format("{}{}: {}", out.size() > 1 ? ", " : "", json_str(key), value);
  };
  field("file", json_str(o.file));
  field("schema_version", fmt::format("{}", sg::schema_version));
  field("generator_version", json_str(p.generator_version));
  field("git_commit", json_str(p.git_commit));
  field("created_utc", json_str(p.created_utc));
  field("rock_model", json_str(p.rock_model));
  field("geometry", json_str(p.geometry));
  field("grain_size", json_str(p.grain_size));
  field("initial_pillar_height_mm", json_num(units::mm_from_m(p.initial_pillar_height_m)));
  field("initial_pillar_height_source", json_str(p.initial_pillar_height_source));
  field("plan", json_str(p.plan_text));
  const auto shape = a.shape();
  field("shape", fmt::format("[{}, {}, {}, {}, {}]", shape[0], shape[1], shape[2], shape[3], shape[4]));
  std::string mesh = "[";
  for (std::size_t i = 0; i < a.mesh.size(); ++i) {
    const sg::Mesh& m = a.mesh[i];
    mesh += fmt::format("{}{{\"label\": {}, \"d_min_mm\": {}, \"d_max_mm\": {}, \"d_ave_mm\": {}}}",
                        i ? ", " : "", json_str(m.label), json_num(units::mm_from_m(m.d_min_m)),
                        json_num(units::mm_from_m(m.d_max_m)), json_num(units::mm_from_m(m.d_ave_m)));
  }
  std::string axes = "{\"mesh\": " + mesh + "]";
  for (const AxisView& v : numeric_axes(a))
    axes += fmt::format(", {}: {}", json_str(v.key), json_array(v.values));
  field("axes", axes + "}");
  field("nodes", fmt::format("{}", s.nodes));
  field("valid_nodes", fmt::format("{}", s.valid));
  field("valid_fraction",
        json_num(s.nodes ? static_cast<double>(s.valid) / static_cast<double>(s.nodes) : 0.0));
  field("seeds",
        fmt::format("{{\"min\": {}, \"max\": {}, \"total\": {}}}", s.seeds_min, s.seeds_max, s.seeds_total));
  std::string fields = "[";
  for (std::size_t i = 0; i < s.fields.size(); ++i) {
    const FieldStats& f = s.fields[i];
    fields +=
        fmt::format("{}{{\"name\": {}, \"units\": {}, \"min\": {}, \"max\": {}, \"spread_max\": {}}}",
                    i ? ", " : "", json_str(sg::field_name(f.field)), json_str(field_display(f.field).units),
                    json_num(f.min), json_num(f.max), json_num(f.spread_max));
  }
  field("fields", fields + "]");
  fmt::print("{}}}\n", out);
}

void print_text(const TableInfoOptions& o, const sg::Table& t, const Summary& s) {
  const sg::Axes& a = t.axes;
  const sg::Provenance& p = t.provenance;
  const auto row = [](const char* label, const std::string& value) {
    fmt::print("  {:<18} {}\n", label, value);
  };
  fmt::print("chanfrac response table {}\n", o.file);
  row("schema version", fmt::format("{}", p.schema_version));
  row("integrity", p.checksummed ? "every dataset's checksum verified (Fletcher-32)"
                                 : fmt::format("not checked (schema {} has no checksums)", p.schema_version));
  row("generator", fmt::format("{} (git {})", p.generator_version, p.git_commit));
  row("created (UTC)", p.created_utc);
  row("rock model", p.rock_model);
  row("geometry", p.geometry);
  row("grain size", fmt::format("{} (how the DEM grains were sized from the paper's Table 2)", p.grain_size));
  row("initial pillar height", fmt::format("{:.4g} mm ({})", units::mm_from_m(p.initial_pillar_height_m),
                                           p.initial_pillar_height_source));
  const auto shape = a.shape();
  fmt::print("axes, shape [{}, {}, {}, {}, {}] = {} nodes:\n", shape[0], shape[1], shape[2], shape[3],
             shape[4], s.nodes);
  std::string mesh;
  for (const sg::Mesh& m : a.mesh) {
    mesh +=
        fmt::format("{}{} (d {:.4g}-{:.4g} mm, d_ave {:.4g} mm)", mesh.empty() ? "" : ", ", m.label,
                    units::mm_from_m(m.d_min_m), units::mm_from_m(m.d_max_m), units::mm_from_m(m.d_ave_m));
  }
  row("mesh", mesh + " (the DEM grains)");
  std::string sieve;
  for (const sg::Mesh& m : a.mesh) {
    sieve += fmt::format("{}{} {}", sieve.empty() ? "" : ", ", m.label,
                         model::is_proppant_mesh(m.label)
                             ? fmt::format("{:.4g} mm", units::mm_from_m(model::d_ave_m(m.label)))
                             : std::string("not in the catalogue"));
  }
  row("sieve d_ave", sieve + " (model/mesh.hpp; the analytical model's d_ave)");
  for (const AxisView& v : numeric_axes(a)) {
    row(v.label, fmt::format("{}{}{}", join(v.values), v.unit[0] ? " " : "", v.unit));
  }
  row("valid nodes",
      fmt::format("{} of {} ({:.4g} %)", s.valid, s.nodes,
                  s.nodes ? 100.0 * static_cast<double>(s.valid) / static_cast<double>(s.nodes) : 0.0));
  row("seeds per node",
      s.valid ? fmt::format("{} to {} ({} DEM runs in all)", s.seeds_min, s.seeds_max, s.seeds_total)
              : std::string("none (no valid node)"));
  fmt::print("fields (over valid nodes):\n");
  fmt::print("  {:<18} {:<6} {:>12} {:>12} {:>12}\n", "name", "units", "min", "max", "max spread");
  for (const FieldStats& f : s.fields) {
    fmt::print("  {:<18} {:<6} {:>12.6g} {:>12.6g} {:>12.6g}\n", sg::field_name(f.field),
               field_display(f.field).units, f.min, f.max, f.spread_max);
  }
  fmt::print("plan:\n");
  std::string line;
  for (char ch : p.plan_text + (p.plan_text.empty() || p.plan_text.back() == '\n' ? "" : "\n")) {
    if (ch == '\n') {
      fmt::print("  | {}\n", line);
      line.clear();
    } else {
      line += ch;
    }
  }
}

void run_table_info(const TableInfoOptions& o) {
  if (o.format != "text" && o.format != "json") {
    throw UserError{fmt::format("--format {} is not one of: text, json", o.format)};
  }
  sg::Table t;
  try {
    t = chanfrac::campaign::read_checked_table(o.file);
  } catch (const sg::TableError& e) {
    throw UserError{fmt::format("cannot use table: {}", e.what())};
  }
  const Summary s = summarise(t);
  if (o.format == "json") {
    print_json(o, t, s);
  } else {
    print_text(o, t, s);
  }
}

}  // namespace

void setup_table(CLI::App& app) {
  CLI::App* table = app.add_subcommand("table", "Inspect DEM response tables (HDF5, DESIGN.md section 6)");
  table->footer("Example:\n  chanfrac table info data/tables/default.h5");
  table->require_subcommand(1);
  auto info_opts = std::make_shared<TableInfoOptions>();
  CLI::App* info = table->add_subcommand(
      "info", "Schema, provenance, axes with units, field ranges over valid nodes, valid fraction and seeds");
  info->add_option("FILE", info_opts->file, "response table (.h5)")->required();
  info->add_option("--format", info_opts->format, "output format: text or json")->capture_default_str();
  info->footer(
      "Examples:\n  chanfrac table info data/tables/default.h5\n  chanfrac table info "
      "share/chanfrac/tables/default-20-40.h5 --format json");
  info->callback([info_opts] { run_table_info(*info_opts); });
}

}  // namespace chanfrac::cli
