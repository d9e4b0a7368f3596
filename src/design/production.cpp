#include "design/production.hpp"

#include <cmath>
#include <stdexcept>

#include "model/require.hpp"

namespace chanfrac::design {

using model::detail::num;
using model::detail::reject;
using model::detail::require_positive;

namespace {
constexpr double kFitLo = 0.1;  // F_CD range of the Cinco-Ley fit
constexpr double kFitHi = 1000.0;
constexpr double kLowSlope = 0.2807;          // r_w' = 0.2807 K/k for F_CD < 0.1
constexpr double kStandardGravity = 9.80665;  // m/s²
}  // namespace

double dimensionless_conductivity(double conductivity, double permeability, double half_length) {
  require_positive("fracture conductivity K [m3]", conductivity);
  require_positive("reservoir permeability k [m2]", permeability);
  require_positive("fracture half-length x_f [m]", half_length);
  return conductivity / (permeability * half_length);
}

double cinco_ley_f(double fcd) {
  if (!(fcd >= kFitLo && fcd <= kFitHi)) reject("F_CD of the Cinco-Ley fit", fcd, "[0.1, 1000]");
  const double u = std::log(fcd);
  return (1.65 - 0.328 * u + 0.116 * u * u) / (1.0 + 0.18 * u + 0.064 * u * u + 0.005 * u * u * u);
}

EffectiveRadius effective_wellbore_radius(double fcd, double half_length) {
  require_positive("dimensionless fracture conductivity F_CD", fcd);
  require_positive("fracture half-length x_f [m]", half_length);
  if (fcd < kFitLo) return {kLowSlope * fcd * half_length, RadiusRegime::kLowConductivity};
  if (fcd > kFitHi) return {0.5 * half_length, RadiusRegime::kInfinite};
  return {half_length * std::exp(-cinco_ley_f(fcd)), RadiusRegime::kCincoLeyFit};
}

double folds_of_increase(double effective_radius, const DrainageAssumptions& a) {
  require_positive("wellbore radius r_w [m]", a.wellbore_radius);
  require_positive("drainage radius r_e [m]", a.drainage_radius);
  require_positive("effective wellbore radius r_w' [m]", effective_radius);
  if (!(a.drainage_radius > a.wellbore_radius)) {
    reject("drainage radius r_e [m]", a.drainage_radius, "(r_w = " + num(a.wellbore_radius) + " m, inf)");
  }
  const double den = std::log(a.drainage_radius / effective_radius) - 0.75;
  if (!(den > 0.0)) {
    throw std::invalid_argument("effective wellbore radius r_w' = " + num(effective_radius) +
                                " m is too large for the drainage radius r_e = " + num(a.drainage_radius) +
                                " m: pseudo-radial flow needs ln(r_e/r_w') > 0.75 (r_w' < " +
                                num(a.drainage_radius * std::exp(-0.75)) + " m)");
  }
  // A fracture poorer than the open hole (r_w' < r_w) is allowed: J/J0 < 1 is a damaged completion.
  return (std::log(a.drainage_radius / a.wellbore_radius) - 0.75) / den;
}

double half_length_from_proppant(double proppant_bulk_volume, double fracture_height, double layer_thickness,
                                 double areal_fraction) {
  require_positive("proppant bulk volume [m3]", proppant_bulk_volume);
  require_positive("fracture height [m]", fracture_height);
  require_positive("propped layer thickness [m]", layer_thickness);
  if (!(areal_fraction > 0.0 && areal_fraction <= 1.0))
    reject("propped areal fraction", areal_fraction, "(0, 1]");
  return proppant_bulk_volume / (2.0 * fracture_height * layer_thickness * areal_fraction);
}

double initial_pore_pressure(double depth, double pressure_coefficient) {
  model::detail::require_non_negative("depth [m]", depth);
  require_positive("pressure coefficient [kg/m3]", pressure_coefficient);
  return pressure_coefficient * kStandardGravity * depth;
}

double effective_closure_stress(double min_horizontal_stress, double flowing_pressure) {
  require_positive("minimum horizontal stress [Pa]", min_horizontal_stress);
  model::detail::require_non_negative("bottom-hole flowing pressure [Pa]", flowing_pressure);
  if (!(flowing_pressure < min_horizontal_stress)) {
    reject("bottom-hole flowing pressure [Pa]", flowing_pressure,
           "[0, " + num(min_horizontal_stress) + ") (below the minimum horizontal stress)");
  }
  return min_horizontal_stress - flowing_pressure;
}

}  // namespace chanfrac::design
