#pragma once
// The sensitivity report (DESIGN.md §9): from a response table (and optionally wells), the paper's
// parametric figures (Figs. 10–20, 23), per-well K(τ) panels, a tornado chart and Sobol indices, written
// to a directory the caller gives as
//   index.html                      one page referencing every figure, with captions and skip reasons
//   <figure>.png / .svg              drawn by gnuplot (report/plot.hpp)
//   <figure>.csv                     the data of the figure, one row per plotted value with its full
//                                    conditions: panel, series, mesh, d_ave_mm (the sieve d_ave the
//                                    model used), table_d_ave_mm (the table's mesh coordinate, its DEM
//                                    grains' d_ave), concentration_kg_m2, modulus_GPa, tau,
//                                    closure_stress_MPa, lambda, quantity, value
//   <figure>.gp                      the gnuplot script (re-runnable in DIR)
// Every value comes from the surrogate (φ, w_f, bond failures) and the analytical model:
//   K = k_0 w_f,  k_p = d_ave² φ³ / (180 (1 − φ)²),  k_f = w_f² / 12,  r/l = √(τ / (π (1 + τ)))
// (model/conductivity.hpp, d_ave the sieve d_ave of design::analytic_d_ave_m), K(τ) from
// design::conductivity_m3, τ* and K* from design::optimum (the design's own method), the band from
// design::design: the report has no conductivity chain or optimiser of its own. Quantities in the CSV carry
// their unit in the name: porosity [-], aperture_mm, conductivity_um2_cm, bond_failures [-], tau_star,
// band_lo, band_hi, K_star_um2_cm, tau_pumped, K_star_change_pct, tau_star_change_pct.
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
  std::string mesh;            ///< 20/40, or the table mesh whose sieve d_ave is nearest 20/40's
  double d_ave_m;              ///< its sieve d_ave (the analytical model's, model/mesh.hpp)
  double mesh_coordinate_m;    ///< its mesh_d_ave in the table (the DEM grains'), the surrogate's coordinate
  double concentration_kg_m2;  ///< nearest 8 kg/m²
  double modulus_Pa;           ///< nearest 32 GPa
  double tau;                  ///< nearest 0.75
  double stress_Pa;            ///< nearest 41.4 MPa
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
  std::string factor;                    ///< "σ", "E", "d_ave", "c"
  std::string step;                      ///< "±10 %" or "± one table step"
  double low_value, high_value;          ///< the factor's values (SI) at the low and high end
  double K_star_low_m3, K_star_high_m3;  ///< design::optimum at the low and high end
  double tau_star_low, tau_star_high;
  std::string note;  ///< clamping to the table edge, if any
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

/// Write the whole report into `dir` (created if missing; existing files of the same names are
/// replaced). Throws std::invalid_argument for bad options, PlotError if gnuplot fails.
Summary write_report(const surrogate::Surrogate& s, std::span<const wells::Well> wells,
                     const std::filesystem::path& dir, const Options& options);

}  // namespace chanfrac::report
