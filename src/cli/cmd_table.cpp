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
#include "commands.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"
#include "surrogate/table.hpp"
#include "surrogate/table_info.hpp"
#include "surrogate/table_io.hpp"

namespace chanfrac::cli {

namespace {

namespace sg = chanfrac::surrogate;
using sg::AxisView;
using sg::field_display;
using sg::FieldStats;
using sg::numeric_axes;
using sg::summarise;
using sg::Summary;

struct TableInfoOptions {
  std::string file;
  std::string format = "text";
};

std::string join(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += fmt::format("{}{:.6g}", out.empty() ? "" : ", ", x);
  return out;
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
  if (p.schema_version >= 3) {
    row("closed nodes", fmt::format("{} (fracture closed: K = 0)", s.closed));
    row("per-seed values", s.seeds_stored ? fmt::format("{} seeds", s.seeds_stored) : std::string("none"));
    row("conventional", t.conventional ? fmt::format("{} nodes, {} valid, {} closed (tau {})",
                                                     s.conventional_nodes, s.conventional_valid,
                                                     s.conventional_closed, join(t.conventional->axes.tau))
                                       : std::string("none"));
  }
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
    fmt::print("{}", sg::table_info_json(o.file, t, s));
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
