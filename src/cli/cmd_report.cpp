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
  fmt::print("Report: {}/index.html ({:.1f} s)\n", o.out, seconds);
}

}  // namespace

void setup_report(CLI::App& app) {
  auto opt = std::make_shared<ReportOptions>();
  auto* sub = app.add_subcommand(
      "report",
      "Sensitivity report of a response table: the paper's parametric figures, per-well K(τ), "
      "tornado and Sobol indices, as PNG/SVG + CSV and one HTML page");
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
  sub->footer(
      "Example:\n  chanfrac report --table data/tables/default.h5 --wells data/wells/shengli-a11.csv --out "
      "/tmp/report");
  sub->callback([opt] { run_report(*opt); });
}

}  // namespace chanfrac::cli
