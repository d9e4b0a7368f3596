#pragma once
// The sensitivity report (DESIGN.md §9): from a response table (and optionally wells), the paper's
// parametric figures (Figs. 10–20, 23), per-well K(τ) panels, a tornado chart and Sobol indices, written
// to a directory the caller gives as
//   index.html                      one page referencing every figure, with captions and skip reasons
//   <figure>.png / .svg              drawn by gnuplot (report/plot.hpp)
//   <figure>.csv                     the data of the figure, one row per plotted value with its full
//                                    conditions: panel, series, mesh, d_ave_mm, concentration_kg_m2,
//                                    modulus_GPa, tau, closure_stress_MPa, lambda, quantity, value
//   <figure>.gp                      the gnuplot script (re-runnable in DIR)
// Every value comes from the surrogate (φ, w_f, bond failures) and the analytical model:
//   K = k_0 w_f,  k_p = d_ave² φ³ / (180 (1 − φ)²),  k_f = w_f² / 12,  r/l = √(τ / (π (1 + τ)))
// (model/conductivity.hpp), τ* and the band from design::design. Quantities in the CSV carry their unit
// in the name: porosity [-], aperture_mm, conductivity_um2_cm, bond_failures [-], tau_star, band_lo,
// band_hi, K_star_um2_cm, tau_pumped, K_star_change_pct, tau_star_change_pct.
//
// Conditions that the paper fixes (20/40 mesh, c = 8 kg/m², E = 32 GPa, σ = 41.4 MPa) and the base τ
// (the paper does not state τ for Figs. 10–13, 17–20; we take the table value nearest its optimum
// τ = 0.75, with the 10 mm pillar of the channel cell) are mapped to the nearest table value; the caption
// says so when the table lacks the exact value. A figure needing ≥ 2 values of an axis the table does
// not have is skipped and listed with the reason.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "report/sobol.hpp"
#include "surrogate/interpolator.hpp"
#include "wells/wells.hpp"

namespace chanfrac::report {

struct Options {
  double band_fraction = 0.9;       ///< f of the τ band K ≥ f K(τ*), passed to design
  std::size_t sobol_samples = 256;  ///< N of the Sobol analysis (indices are computed at N and 2N)
  double sobol_tolerance = 0.05;    ///< convergence: max |index(2N) − index(N)| must stay below this
  std::string gnuplot = "gnuplot";  ///< the gnuplot executable
};

/// The base point of the report: requested (paper) values mapped to table values.
struct BaseCase {
  std::string mesh;  ///< label of the table mesh nearest 20/40 (d_ave 0.63 mm)
  double d_ave_m;
  double concentration_kg_m2;      ///< nearest 8 kg/m²
  double modulus_Pa;               ///< nearest 32 GPa
  double tau;                      ///< nearest 0.75
  double stress_Pa;                ///< nearest 41.4 MPa
  std::vector<std::string> notes;  ///< one line per value that is not what the paper used
};

/// One written figure (file names relative to the report directory).
struct FigureRecord {
  std::string id;  ///< file stem, e.g. "fig10_porosity_aperture_by_mesh"
  std::string title;
  std::string caption;   ///< conditions, units, table-nearest notes
  std::size_t rows = 0;  ///< data rows in the CSV
};

struct SkippedFigure {
  std::string id;
  std::string title;
  std::string reason;
};

/// One tornado row: a factor moved down and up around the base point.
struct TornadoRow {
  std::string factor;            ///< "σ", "E", "d_ave", "c"
  std::string step;              ///< "±10 %" or "± one table step"
  double low_value, high_value;  ///< the factor's values (SI) at the low and high end
  double K_star_low_m3, K_star_high_m3;
  double tau_star_low, tau_star_high;
  std::string note;  ///< clamping to the table edge, if any
};

/// K* = max over the table's τ range of K(τ) at (d_ave, c, E, σ), and its τ*.
struct Optimum {
  double tau_star;
  double K_star_m3;
};

/// Sobol analysis of one output over the table's domain.
struct SobolReport {
  std::string output;               ///< "K*" or "K at τ = ..."
  std::vector<std::string> inputs;  ///< the inputs varied (axes with ≥ 2 table values)
  SobolResult result;
};

struct Summary {
  BaseCase base;
  std::vector<FigureRecord> figures;
  std::vector<SkippedFigure> skipped;
  std::vector<TornadoRow> tornado;
  std::vector<SobolReport> sobol;
  std::vector<std::string> notes;  ///< e.g. wells outside the table
};

/// K(τ) chain at one point: surrogate φ and w_f at q, model::evaluate with d_ave of q's mesh and
/// r/l from q.tau. Throws surrogate::OutOfTable outside the table.
double conductivity_m3(const surrogate::Surrogate& s, const surrogate::Query& q);

/// τ* and K* at q (q.tau ignored): K at the table's τ nodes and midpoints, then Brent's method (GSL) in
/// the interval around the best sample; an edge maximum is returned at the edge. The mesh may be given
/// as a d_ave (the sensitivity analysis moves it continuously); at a table mesh label it agrees with
/// design::design.
Optimum optimum(const surrogate::Surrogate& s, const surrogate::Query& q);

/// Write the whole report into `dir` (created if missing; existing files of the same names are
/// replaced). Throws std::invalid_argument for bad options, PlotError if gnuplot fails.
Summary write_report(const surrogate::Surrogate& s, std::span<const wells::Well> wells,
                     const std::filesystem::path& dir, const Options& options);

}  // namespace chanfrac::report
