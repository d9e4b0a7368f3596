// Pulse schedule from Eqs. 2–5 (see pulse.hpp).
#include "model/pulse.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/conductivity.hpp"
#include "model/require.hpp"

namespace chanfrac::model {

PulseSchedule pulse_schedule(double tau, const PumpSetup& pump, std::optional<double> pillar_radius_m,
                             std::optional<double> period_s) {
  detail::require_open("tau", tau, 0.0, tau_max);
  detail::require_positive("pump rate Q [m^3/s]", pump.rate_m3_per_s);
  detail::require_positive("perforations N", pump.perforations);
  if (!(pump.efficiency > 0.0 && pump.efficiency <= 1.0)) {
    detail::reject("perforation efficiency eta", pump.efficiency, "(0, 1]");
  }
  detail::require_positive("initial aperture w0 [m]", pump.initial_aperture_m);
  if (pillar_radius_m.has_value() == period_s.has_value()) {
    throw std::invalid_argument(
        "pulse_schedule: give exactly one of the pillar radius and the pulse period (got " +
        std::string(pillar_radius_m ? "both" : "neither") + ")");
  }

  PulseSchedule s{};
  s.tau = tau;
  s.r_over_l = r_over_l_from_tau(tau);
  // Fluid volume per unit time reaching one effective perforation's share of the fracture.
  const double q = pump.rate_m3_per_s / (pump.perforations * pump.efficiency);
  const double w0 = pump.initial_aperture_m;
  if (pillar_radius_m) {
    detail::require_positive("pillar radius [m]", *pillar_radius_m);
    s.pillar_radius_m = *pillar_radius_m;
    s.spacing_m = s.pillar_radius_m / s.r_over_l;
    s.t_p_s = std::numbers::pi * s.pillar_radius_m * s.pillar_radius_m * w0 / q;  // Eq. 2
    s.t_tot_s = s.spacing_m * s.spacing_m * w0 / q;                               // Eq. 3
  } else {
    detail::require_positive("pulse period t_tot [s]", *period_s);
    s.t_tot_s = *period_s;
    s.spacing_m = std::sqrt(s.t_tot_s * q / w0);  // Eq. 3
    s.pillar_radius_m = s.r_over_l * s.spacing_m;
    s.t_p_s = s.t_tot_s * tau / (1.0 + tau);  // Eqs. 2–4: t_p/t_tot = π(r/l)² = τ/(1 + τ)
  }
  s.t_f_s = s.t_p_s / tau;  // Eq. 5 (equals t_tot − t_p, Eq. 4)
  return s;
}

}  // namespace chanfrac::model
