#pragma once
// τ-band design for one well (DESIGN.md §7): K(τ) from surrogate + analytical model, τ* by NLopt
// (global then local), band edges where K = f K(τ*) by GSL root finding, stability along the band,
// recommended τ, pulse schedule.
#include <optional>
#include <string>
#include <vector>

#include "model/conductivity.hpp"
#include "model/pulse.hpp"
#include "surrogate/interpolator.hpp"
#include "wells/wells.hpp"

namespace chanfrac::design {

inline constexpr double default_concentration_kg_m2 = 8.0;  // paper's base case
inline constexpr double lambda_screen = 275.0;              // Schlumberger (2012), via paper §5.2

struct Options {
  double band_fraction = 0.9;       ///< f in K ≥ f K(τ*), in (0, 1)
  bool allow_extrapolation = false;
  int samples = 64;                 ///< K(τ) samples reported along the curve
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
  double height_retention;       ///< pillar height / initial height (6 mm)
};

struct Result {
  Conditions conditions;
  double lambda;
  double tau_star;
  double K_star_m3;
  double band_lo, band_hi;          ///< τ interval where K ≥ f K*
  bool band_lo_at_table_edge = false, band_hi_at_table_edge = false;
  double tau_recommended;
  std::string recommendation_rule;  ///< the rule, in words, that gave tau_recommended
  std::vector<CurvePoint> curve;    ///< K(τ) over the table's τ range
  CurvePoint at_star, at_lo, at_hi, at_recommended;
  std::optional<model::PulseSchedule> schedule;
  std::optional<double> tau_pumped;
  std::optional<bool> pumped_in_band;
  std::vector<std::string> warnings;  ///< λ screen, extrapolation, default concentration, ...
};

/// K(τ) at the conditions (throws surrogate::OutOfTable outside the table unless extrapolating).
CurvePoint evaluate_at(const surrogate::Surrogate& s, const Conditions& c, double tau, const Options& o);

Result design(const surrogate::Surrogate& s, const Conditions& c, const Options& o);

/// Design for a well: conditions from the well (default concentration if absent, with a warning),
/// plus pumped τ vs band and the pulse schedule if the well gives the pump set-up.
Result design_well(const surrogate::Surrogate& s, const wells::Well& w, const Options& o);

}  // namespace chanfrac::design
