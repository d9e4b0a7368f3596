// The sensitivity report: the base case and the order of the figures. The figures are built by role in
// figures_stress.cpp, figures_tau.cpp, sensitivity.cpp; the page in html.cpp (report.hpp: file layout).
#include "report/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "design/design.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"
#include "report/figure.hpp"

namespace chanfrac::report {

namespace fs = std::filesystem;
using surrogate::Surrogate;
using namespace detail;

namespace {

BaseCase choose_base(const Surrogate& s, const design::OutUnits& u, AxisNotes& notes) {
  const surrogate::Axes& ax = s.table().axes;
  BaseCase b;
  std::size_t im = 0;
  bool found = false;
  for (std::size_t i = 0; i < ax.mesh.size(); ++i) {
    if (ax.mesh[i].label == paper_mesh) im = i, found = true;
  }
  if (!found) {  // nearest by sieve d_ave (the catalogue's), never by the table's DEM grain size
    const double want = model::d_ave_m(paper_mesh);
    const auto sieve = [&s](const surrogate::Mesh& m) { return design::analytic_d_ave_m(s, m.label); };
    for (std::size_t i = 1; i < ax.mesh.size(); ++i) {
      if (std::abs(sieve(ax.mesh[i]) - want) < std::abs(sieve(ax.mesh[im]) - want)) im = i;
    }
    b.notes.push_back(fmt::format("No 20/40 mesh in the table: {} (d_ave {}) used.", ax.mesh[im].label,
                                  u.small_text(sieve(ax.mesh[im]))));
    notes[static_cast<std::size_t>(Axis::mesh)] = b.notes.back();
  }
  b.mesh = ax.mesh[im].label;
  b.d_ave_m = design::analytic_d_ave_m(s, b.mesh);
  b.mesh_coordinate_m = ax.mesh[im].d_ave_m;
  // Each value in the display units ("c = 1.639 lb/ft²"), through the captions' own formatters.
  const auto pick = [&b, &notes](Axis which, const std::vector<double>& axis, double want, auto text) {
    const Pick p = nearest(axis, want);
    if (!p.exact) {
      b.notes.push_back(fmt::format("{} requested, table value {} used.", text(want), text(p.value)));
      notes[static_cast<std::size_t>(which)] = b.notes.back();
    }
    return p.value;
  };
  b.concentration_kg_m2 = pick(Axis::concentration, ax.concentration_kg_m2, paper_concentration,
                               [&u](double v) { return conc_text(u, v); });
  b.modulus_Pa =
      pick(Axis::modulus, ax.modulus_Pa, paper_modulus_Pa, [&u](double v) { return mod_text(u, v); });
  b.tau = pick(Axis::tau, ax.tau, paper_tau, [](double v) { return tau_text(v); });
  b.stress_Pa =
      pick(Axis::stress, ax.stress_Pa, paper_stress_Pa, [&u](double v) { return stress_text(u, v); });
  return b;
}

}  // namespace

double tornado_effect(const TornadoRow& r) {
  return std::max(std::abs(r.K_star_high_m3 - r.K_star_base_m3),
                  std::abs(r.K_star_low_m3 - r.K_star_base_m3));
}

Summary write_report(const Surrogate& s, std::span<const wells::Well> wells, const fs::path& dir,
                     const Options& options) {
  if (!(options.band_fraction > 0.0 && options.band_fraction < 1.0)) {
    throw std::invalid_argument(
        fmt::format("report: band_fraction = {} outside (0, 1)", options.band_fraction));
  }
  if (options.sobol_samples < 8) {
    throw std::invalid_argument(fmt::format("report: sobol_samples = {} must be ≥ 8", options.sobol_samples));
  }
  if (options.replicates != 0 && options.replicates < 10) {
    throw std::invalid_argument(fmt::format("report: replicates = {} must be 0 or ≥ 10", options.replicates));
  }
  if (!(options.sobol_tolerance > 0.0)) {
    throw std::invalid_argument(
        fmt::format("report: sobol_tolerance = {} must be > 0", options.sobol_tolerance));
  }
  fs::create_directories(dir);
  Summary summary;
  const auto& ax = s.table().axes;
  AxisNotes notes;
  summary.base = choose_base(s, options.units, notes);
  design::Options dopt;
  dopt.band_fraction = options.band_fraction;
  dopt.allow_extrapolation = options.clamp;
  dopt.units = options.units;  // the prose of the designs (stress basis, warnings) in the page's units
  summary.table_has_conventional = s.has_conventional();
  Context cx{s, ax, options, options.units, dir, summary, dopt, notes};
  // The answer first (the page's order): the wells' designs, the comparison with the paper, then the
  // figures.
  design_wells(cx, wells);
  paper_comparison(cx);
  figure_wells(cx);
  figure_wells_tornado(cx);
  figure_api_steps(cx);
  figures_vs_stress(cx);
  figure_16(cx);
  figures_lambda(cx);
  figure_23(cx);
  sensitivity_tornado(cx);
  sensitivity_sobol(cx);
  write_html(dir / "index.html", s, summary, options);
  return summary;
}

}  // namespace chanfrac::report
