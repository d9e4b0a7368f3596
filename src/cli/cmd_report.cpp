// `chanfrac report`: the sensitivity report (report/report.hpp) of a response table, optionally with
// wells: writes DIR/index.html with every figure as PNG + SVG + CSV + gnuplot script, and prints a
// summary (figures written and skipped, base case, Sobol indices and their convergence, time taken).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "campaign/table_check.hpp"
#include "commands.hpp"
#include "design/design_output.hpp"
#include "exit_codes.hpp"
#include "report/report.hpp"
#include "surrogate/interpolator.hpp"
#include "surrogate/table_io.hpp"
#include "wells/wells.hpp"

namespace chanfrac::cli {

namespace {

struct ReportOptions {
  std::string table;
  std::string wells;
  std::string out;
  double band_fraction = 0.9;
  std::size_t sobol_samples = 256;
  double sobol_tolerance = 0.05;
  std::string gnuplot = "gnuplot";
  int replicates = 100;
  bool clamp = false;
  std::string units = "si";
};

void run_report(const ReportOptions& o) {
  if (!(o.band_fraction > 0.0 && o.band_fraction < 1.0)) {
    throw UserError{fmt::format("--band-fraction {} is outside the allowed range (0, 1)", o.band_fraction)};
  }
  if (o.sobol_samples < 8) {
    throw UserError{fmt::format("--sobol-samples {} is below the minimum 8", o.sobol_samples)};
  }
  if (!(o.sobol_tolerance > 0.0)) {
    throw UserError{fmt::format("--sobol-tolerance {} must be > 0", o.sobol_tolerance)};
  }
  if (o.replicates != 0 && o.replicates < 10) {
    throw UserError{fmt::format("--replicates {} must be 0 (no intervals) or >= 10", o.replicates)};
  }
  if (o.units != "si" && o.units != "field") {
    throw UserError{fmt::format("--units {} is not one of: si, field", o.units)};
  }
  const auto t0 = std::chrono::steady_clock::now();
  surrogate::Table table;
  try {
    table = campaign::read_checked_table(o.table);
  } catch (const surrogate::TableError& e) {
    throw UserError{e.what()};
  }
  const surrogate::Surrogate s(std::move(table));
  std::vector<wells::Well> wells;
  if (!o.wells.empty()) {
    wells::WellFile wf;
    try {
      wf = wells::read_wells(o.wells);
    } catch (const std::runtime_error& e) {
      throw UserError{e.what()};
    }
    for (const auto& e : wf.errors) fmt::print(stderr, "chanfrac report: well skipped: {}\n", e.message);
    wells = std::move(wf.wells);
  }
  report::Options ro;
  ro.band_fraction = o.band_fraction;
  ro.sobol_samples = o.sobol_samples;
  ro.sobol_tolerance = o.sobol_tolerance;
  ro.gnuplot = o.gnuplot;
  ro.replicates = o.replicates;
  ro.clamp = o.clamp;
  ro.units = design::OutUnits{o.units == "field"};
  const report::Summary sum = report::write_report(s, wells, o.out, ro);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto& b = sum.base;
  fmt::print("Base case: {} mesh, c = {:g} kg/m², E = {:g} GPa, τ = {:g}, σ = {:g} MPa\n", b.mesh,
             b.concentration_kg_m2, b.modulus_Pa * 1e-9, b.tau, b.stress_Pa * 1e-6);
  for (const auto& n : b.notes) fmt::print("  {}\n", n);
  fmt::print("Figures written: {}\n", sum.figures.size());
  for (const auto& f : sum.figures) fmt::print("  {:<44} {:>6} rows\n", f.id, f.rows);
  if (!sum.skipped.empty()) {
    fmt::print("Figures skipped: {}\n", sum.skipped.size());
    for (const auto& sk : sum.skipped) fmt::print("  {:<44} {}\n", sk.id, sk.reason);
  }
  for (const auto& n : sum.notes) fmt::print("Note: {}\n", n);
  for (const auto& sr : sum.sobol) {
    const auto& r = sr.result;
    fmt::print("Sobol indices of {} (N = {} and 2N = {}, {} model runs, {} rows dropped):\n", sr.output,
               r.at_n.samples, r.at_2n.samples, r.evaluations, r.at_2n.dropped);
    fmt::print("  {:<6} {:>9} {:>9} {:>9} {:>9}\n", "input", "S_i(N)", "S_i(2N)", "ST_i(N)", "ST_i(2N)");
    for (std::size_t i = 0; i < sr.inputs.size(); ++i) {
      fmt::print("  {:<6} {:>9.4f} {:>9.4f} {:>9.4f} {:>9.4f}\n", sr.inputs[i], r.at_n.first_order[i],
                 r.at_2n.first_order[i], r.at_n.total[i], r.at_2n.total[i]);
    }
    fmt::print("  max |index(2N) - index(N)| = {:.4f} {} tolerance {:g}: {}\n", r.max_change,
               r.converged ? "<" : "≥", r.tolerance, r.converged ? "converged" : "NOT converged");
  }
  std::size_t designed = 0, clamped = 0;
  for (const auto& w : sum.wells) {
    designed += w.result ? 1 : 0;
    clamped += w.result && w.result->extrapolated ? 1 : 0;
  }
  if (!sum.wells.empty()) {
    fmt::print("Wells designed: {} of {}{}\n", designed, sum.wells.size(),
               clamped ? fmt::format(" ({} read at the table's edge, --clamp)", clamped) : "");
  }
  fmt::print("Compared with the paper: {} rows computed, {} not possible with this table\n", sum.paper.size(),
             sum.paper_skipped.size());
  fmt::print("Report: {}/index.html ({:.1f} s)\n", o.out, seconds);
  if (clamped > 0) {
    throw UserError{fmt::format("{} of {} wells answered with caveats: read at the table's edge (--clamp); "
                                "the report marks them",
                                clamped, designed),
                    exit_caveats};
  }
}

}  // namespace

void setup_report(CLI::App& app) {
  auto opt = std::make_shared<ReportOptions>();
  auto* sub = app.add_subcommand(
      "report",
      "Design report of a response table: per-well design summary, comparison with the paper, per-well "
      "K(τ), K at the API stress steps, the paper's parametric figures, tornado and Sobol indices, as "
      "PNG/SVG + CSV and one HTML page");
  sub->add_option("--table", opt->table, "Response table (HDF5)")->required()->check(CLI::ExistingFile);
  sub->add_option("--wells", opt->wells, "Well CSV: adds one K(τ) panel per well")->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "Output directory (created; files of the same names replaced)")
      ->required();
  sub->add_option("--band-fraction", opt->band_fraction, "τ band: K ≥ f K(τ*), f in (0, 1)")
      ->capture_default_str();
  sub->add_option("--sobol-samples", opt->sobol_samples, "N of the Sobol analysis (indices at N and 2N)")
      ->capture_default_str();
  sub->add_option("--sobol-tolerance", opt->sobol_tolerance,
                  "Convergence tolerance on max |index(2N) - index(N)|")
      ->capture_default_str();
  sub->add_option("--gnuplot", opt->gnuplot, "gnuplot executable")->capture_default_str();
  sub->add_option("--replicates", opt->replicates,
                  "bootstrap replicates of the per-well intervals on tau*, the band and K* (0: none, >= 10 "
                  "otherwise)")
      ->capture_default_str();
  sub->add_flag("--clamp", opt->clamp,
                "wells outside the table: read at its nearest edge, marked in the summary, exit 4 (as design "
                "--clamp)");
  sub->add_option(
         "--units", opt->units,
         "units of the page and figures: si (MPa, GPa, kg/m^2, mm, K in um2.cm) or field (psi, Mpsi, "
         "lb/ft^2, in, K in mD.ft); the summary gives K in both")
      ->capture_default_str();
  sub->footer(
      "Examples:\n  chanfrac report --table data/tables/default.h5 --wells data/wells/shengli-a11.csv --out "
      "/tmp/report\n  chanfrac report --table data/tables/default.h5 --wells data/wells/shengli-a11.csv "
      "--units field "
      "--out /tmp/report-field\nThe page opens on the per-well design summary; docs/report.md describes it.");
  sub->callback([opt] { run_report(*opt); });
}

}  // namespace chanfrac::cli
