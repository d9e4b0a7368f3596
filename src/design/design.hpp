#pragma once
// τ-band design for one well (DESIGN.md §7): K(τ) from surrogate + analytical model, τ* by NLopt
// (global then local), band edges where K = f K(τ*) by GSL root finding, stability along the band,
// recommended τ, pulse schedule.
//
// Method (all over the table's τ range [τ_0, τ_n], at the well's mesh, c, E, σ):
//   K(τ) = model::evaluate(φ(τ), w_f(τ), d_ave, r/l(τ)).K, φ and w_f interpolated by the surrogate,
//   d_ave the sieve d_ave of the mesh (analytic_d_ave_m).
//   Global stage: K on a dense grid (the table's τ nodes plus `Options::samples` even points, which
//   the band walk and the printed curve reuse) and NLopt GN_DIRECT_L over [τ_0, τ_n]
//   (`Options::global_evaluations`, default 120). Local stage: NLopt LN_BOBYQA from every grid maximum within
//   2 % of the best and from the DIRECT-L optimum, each bounded by its two grid neighbours (x tolerance
//   1e-9). τ* = the best. Band: walking out from τ* along the grid to the first point with K < f K*; the edge
//   is the root of K(τ) − f K* in that grid interval (GSL Brent, x tolerance 1e-10). If K ≥ f K* up to τ_0 or
//   τ_n the band is clipped there and flagged (band_lo_at_table_edge / band_hi_at_table_edge). Recommended τ:
//   the rule of design/recommend.hpp, backed by the table's stability indicators (bond failures, height
//   retention, channel opening) with the thresholds of StabilityThresholds.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "design/cycles.hpp"
#include "design/out_units.hpp"
#include "design/production_types.hpp"
#include "model/conductivity.hpp"
#include "model/pulse.hpp"
#include "surrogate/interpolator.hpp"
#include "wells/wells.hpp"

namespace chanfrac::design {

inline constexpr double default_concentration_kg_m2 = 8.0;  // paper's base case
inline constexpr double lambda_screen = 275.0;              // Schlumberger (2012), via paper §5.2
inline constexpr double lambda_report_tolerance = 0.02;  // |λ_reported − E/σ| / (E/σ) above ⇒ warning

/// Pillar-stability thresholds of the recommendation rule (design/recommend.hpp). The paper gives
/// none; these are the tool's stated choices, user-settable.
struct StabilityThresholds {
  double max_bond_failure_fraction = 0.05;  ///< (tensile + shear) / initial bonds
  double min_height_retention = 0.5;        ///< pillar height / h0
  double min_channel_grains = 1.0;          ///< channel aperture / d_ave
};

/// Bootstrap settings of the intervals (method in design/uncertainty.hpp).
struct UncertaintyOptions {
  int replicates = 100;           ///< bootstrap replicates (≥ 10)
  std::uint64_t seed = 20261217;  ///< fixed: the same table and well give the same intervals
  double coverage = 0.9;          ///< central quantile range, in (0, 1)
};

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double width() const { return hi - lo; }
};

struct Uncertainty {
  Interval tau_star, band_lo, band_hi, K_star_m3;
  int replicates = 0;
  double coverage = 0.0;
  bool spread_available = false;  ///< some node of the table has more than one seed and spread > 0
  std::string method;             ///< which bootstrap ran, in words (design/uncertainty.hpp)
};

struct Options {
  double band_fraction = 0.9;  ///< f in K ≥ f K(τ*), in (0, 1)
  bool allow_extrapolation = false;
  int samples = 64;              ///< K(τ) samples reported along the curve
  int global_evaluations = 120;  ///< DIRECT-L budget over [τ_0, τ_n] (≥ 10)
  /// Intervals from the table's seed spread (design/uncertainty.hpp); std::nullopt: none computed.
  std::optional<UncertaintyOptions> uncertainty;
  StabilityThresholds stability;  ///< of the recommended τ
  DrainageAssumptions drainage;   ///< r_e, r_w of the folds of increase (design_well)
  /// Units of the numbers inside the prose the design writes (stress basis, warnings, notes, assumptions);
  /// every number in Result stays SI.
  OutUnits units{};
};

/// Conditions of one design (SI); built from a Well or given directly (what-if).
struct Conditions {
  std::string mesh;
  double concentration_kg_m2;
  double modulus_Pa;
  double stress_Pa;
};

struct CurvePoint {
  double tau;
  double porosity;
  double aperture_m;
  model::Conductivity k;
  double bond_failure_fraction;  ///< (tensile + shear) / initial bonds
  double height_retention;       ///< pillar height / the table's initial pillar height
  bool extrapolated = false;     ///< the surrogate clamped a coordinate (only with allow_extrapolation)
  /// The query's table cell has a closed node (docs/formats.md "Node states"): K interpolated with K = 0
  /// there; porosity, aperture, k_p, k_f, k_0 and the stability indicators are NaN (undefined).
  bool closed = false;
};

/// Pulse times of Eq. 4 at a given period: t_p = τ t_tot / (1 + τ), t_f = t_tot / (1 + τ).
struct PulseTimes {
  double t_p_s;
  double t_f_s;
  double t_tot_s;
};

struct Result {
  Conditions conditions;
  double lambda;
  double tau_star;
  double K_star_m3;
  double band_lo, band_hi;  ///< τ interval where K ≥ f K*
  bool band_lo_at_table_edge = false, band_hi_at_table_edge = false;
  double tau_recommended;
  std::string recommendation_rule;    ///< the rule, in words, that gave tau_recommended
  std::string recommendation_reason;  ///< why this τ: the indicators that decided
  std::vector<CurvePoint> curve;      ///< K(τ) over the table's τ range
  CurvePoint at_star, at_lo, at_hi, at_recommended;
  std::optional<model::PulseSchedule> schedule;
  std::optional<double> tau_pumped;
  std::optional<bool> pumped_in_band;
  std::vector<std::string> warnings;  ///< λ screen, extrapolation, default concentration, ...
  // Added by the design issue:
  double band_fraction = 0.9;           ///< f used
  bool extrapolated = false;            ///< any evaluation was clamped to the table's edge
  bool default_concentration = false;   ///< the well gave no concentration; 8 kg/m² was used
  bool conventional = false;            ///< the well was fractured conventionally (pumped τ not applicable)
  std::optional<CurvePoint> at_pumped;  ///< K and stability at the pumped τ (inside the table)
  std::optional<PulseTimes> at_pumped_period;  ///< τ_rec split over the well's pumped t_p + t_f
  std::vector<std::string> notes;              ///< informational (e.g. why no pulse schedule was computed)
  std::optional<Uncertainty> uncertainty;      ///< when Options::uncertainty is set
  std::vector<PumpCycle> cycles;               ///< pumped and recommended cycles (design/cycles.hpp)
  std::string cycle_assumptions;               ///< Q, w0 and the proppant relation used for `cycles`
  // The stress the table was read at (design_well):
  double min_horizontal_stress_Pa = 0.0;      ///< σ_hmin of the well
  std::optional<double> flowing_pressure_Pa;  ///< p_wf if given; then conditions.stress_Pa = σ_hmin − p_wf
  std::string stress_basis;                   ///< which stress, in words
  std::optional<Interval> pore_pressure_Pa;   ///< ρ_eq g z at mid-depth, over the pressure-coefficient range
  std::optional<ProductionEstimate> production;  ///< design/well_production.hpp
};

/// d_ave [m] the analytical model (Eq. 6) uses at a mesh coordinate of the table: the sieve d_ave of the
/// catalogue (model/mesh.hpp), whatever grain size the DEM used. For a label, model::d_ave_m(label). For
/// a number (the table's mesh coordinate, the DEM grains' mean diameter as the table stores it), the
/// sieve d_ave interpolated linearly between the table's meshes in that coordinate (exact at each mesh,
/// so a label and its node's number agree): under the paper-radius reading the DEM grains are twice the
/// sieve size and the result is half the coordinate; under sieve-diameter it is the coordinate itself.
/// Throws std::invalid_argument if a mesh label of the table (or the query) is not in the catalogue.
double analytic_d_ave_m(const surrogate::Surrogate& s, const std::variant<std::string, double>& mesh);

/// K(τ) [m³] at q: the surrogate's φ and w_f at q through model::evaluate with analytic_d_ave_m and
/// r/l from q.tau; where q's table cell has a closed corner, K itself interpolated with K = 0 at the
/// closed nodes (docs/formats.md "Node states"). Throws surrogate::OutOfTable outside the table unless
/// extrapolating.
double conductivity_m3(const surrogate::Surrogate& s, const surrogate::Query& q,
                       bool allow_extrapolation = false);

/// τ* = argmax K over the table's τ range at q (q.tau ignored) and K* = K(τ*), by the method above (grid,
/// BOBYQA polish, DIRECT-L); the mesh may be a d_ave (the report moves it continuously). design() finds
/// its τ* the same way.
struct Optimum {
  double tau_star;
  double K_star_m3;
};
Optimum optimum(const surrogate::Surrogate& s, const surrogate::Query& q, const Options& o = {});

/// τ*, K* and the band edges only (no curve, no stability indicators): what design() finds, by the same
/// grid, optimiser and root finder, for callers that need many bands (the uncertainty replicates).
struct Band {
  double tau_star;
  double K_star_m3;
  double band_lo, band_hi;
  bool band_lo_at_table_edge = false, band_hi_at_table_edge = false;
};
Band tau_band(const surrogate::Surrogate& s, const Conditions& c, const Options& o);

/// K(τ) at the conditions (throws surrogate::OutOfTable outside the table unless extrapolating).
CurvePoint evaluate_at(const surrogate::Surrogate& s, const Conditions& c, double tau, const Options& o);

/// Throws std::invalid_argument for band_fraction outside (0, 1), samples < 2 or non-positive conditions;
/// surrogate::OutOfTable if the conditions lie outside the table and extrapolation is off.
Result design(const surrogate::Surrogate& s, const Conditions& c, const Options& o);

/// Design for a well: conditions from the well (default concentration if absent, with a warning),
/// plus pumped τ vs band and the pulse schedule if the well gives the pump set-up.
Result design_well(const surrogate::Surrogate& s, const wells::Well& w, const Options& o);

}  // namespace chanfrac::design
