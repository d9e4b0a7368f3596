#pragma once
// The sensitivity report (DESIGN.md §9; docs/report.md): from a response table (and optionally wells), a
// design deliverable. The page opens on the answer — one row per well from the design's own Result
// (design::design_well: τ* and band with bootstrap intervals, τ_rec and its reason, K*, effective closure
// stress, F_CD, folds of increase, channel/conventional ratio, caveats) — then a table of contents, "where
// this model differs from the paper" (computed from the table at the paper's conditions), the per-well
// K(τ) panels, a per-well tornado of the factors the engineer controls (τ, mesh, c) sorted by effect,
// conductivity at the API 2,000-psi closure steps, the paper's parametric figures (Figs. 10–20, 23), a
// tornado chart around the base point sorted by effect and Sobol indices, and the table's provenance last.
// Written to a directory the caller gives as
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

#include "design/design.hpp"
#include "design/design_output.hpp"
#include "report/sobol.hpp"
#include "surrogate/interpolator.hpp"
#include "wells/wells.hpp"

namespace chanfrac::report {

struct Options {
  double band_fraction = 0.9;       ///< f of the τ band K ≥ f K(τ*), passed to design
  std::size_t sobol_samples = 256;  ///< N of the Sobol analysis (indices are computed at N and 2N)
  double sobol_tolerance = 0.05;    ///< convergence: max |index(2N) − index(N)| must stay below this
  std::string gnuplot = "gnuplot";  ///< the gnuplot executable
  /// Bootstrap replicates of the per-well intervals (design/uncertainty.hpp); 0: no intervals.
  int replicates = 100;
  bool clamp = false;  ///< wells outside the table read at its edge and flagged (design --clamp)
  /// Display units of the page and the figures (`--units si|field`): design's output units. The CSV
  /// beside each figure keeps its SI condition columns; its quantity names carry the unit used.
  design::OutUnits units{};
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
  std::string caption;   ///< what to read from it, conditions, units, table-nearest notes
  std::size_t rows = 0;  ///< data rows in the CSV
  std::string html;      ///< a table of its key values shown under it (may be empty)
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
  std::string note;             ///< clamping to the table edge, if any
  double K_star_base_m3 = 0.0;  ///< K* at the base point
};

/// A tornado row's effect, its sort key (Summary::tornado is sorted by it, largest first): the larger
/// |K*(end) − K*(base)| of its two ends.
double tornado_effect(const TornadoRow& r);

/// One row of a well's tornado: a factor the engineer controls (τ, mesh, c) moved down and up around the
/// well's design, the others held; K read at the design's τ_rec (the τ row moves τ itself).
struct WellTornadoRow {
  std::string factor;               ///< "τ", "mesh", "c"
  std::string step;                 ///< "±10 %", "± one table step", "± one table mesh"
  double low_value, high_value;     ///< the factor's values (SI; mesh: the sieve d_ave [m])
  std::string low_text, high_text;  ///< the same in display units (mesh: its label)
  double K_low_m3, K_high_m3;       ///< K at the low and high end (design::evaluate_at)
  double K_base_m3;                 ///< K of the well's design at τ_rec
  std::string note;                 ///< clamping to the table's range, an end that stays at the base
};

/// A well's tornado, rows sorted by well_tornado_effect, largest first.
struct WellTornado {
  std::string well;
  double tau_recommended;
  std::vector<WellTornadoRow> rows;
};

/// The row's effect, its sort key: the larger |K(end) − K(base)| of its two ends.
double well_tornado_effect(const WellTornadoRow& r);

/// Sobol analysis of one output over the table's domain.
struct SobolReport {
  std::string output;               ///< "K*" or "K at τ = ..."
  std::vector<std::string> inputs;  ///< the inputs varied (axes with ≥ 2 table values)
  SobolResult result;
};

/// One well of the well file as the report's first table shows it: the design's own Result
/// (design::design_well with intervals and production), or why there is none.
struct WellRow {
  std::string id;
  std::string type;
  std::optional<design::Result> result;
  std::string error;  ///< the reason the well has no design (outside the table, bad value)
};

/// One row of "where this model differs from the paper": the model's value computed now from the table
/// at the stated conditions, beside the paper's number quoted as the paper's.
struct PaperRow {
  std::string id;          ///< stable key, e.g. "tau_star", "K_drop_5_10_c8"
  std::string finding;     ///< what is compared
  std::string conditions;  ///< where the model was evaluated (table-nearest values)
  std::string model;       ///< the computed value, as text
  std::string paper;       ///< the paper's value, as text, with its place in the paper
  double model_value;      ///< the computed number (NaN when the row is a trend in words)
};

struct Summary {
  BaseCase base;
  std::vector<WellRow> wells;              ///< every well of the well file, in file order
  std::vector<PaperRow> paper;             ///< where this model differs from the paper
  std::vector<std::string> paper_skipped;  ///< comparisons the table cannot make, with the reason
  std::vector<FigureRecord> figures;
  std::vector<SkippedFigure> skipped;
  std::vector<TornadoRow> tornado;
  std::vector<WellTornado> well_tornado;  ///< per designed well (file order): τ, mesh, c at τ_rec
  std::vector<SobolReport> sobol;
  std::vector<std::string> notes;       ///< e.g. wells outside the table
  bool table_has_conventional = false;  ///< the table holds the conventional reference (/conventional)
};

/// Write the whole report into `dir` (created if missing; existing files of the same names are
/// replaced). Throws std::invalid_argument for bad options, PlotError if gnuplot fails.
Summary write_report(const surrogate::Surrogate& s, std::span<const wells::Well> wells,
                     const std::filesystem::path& dir, const Options& options);

}  // namespace chanfrac::report
