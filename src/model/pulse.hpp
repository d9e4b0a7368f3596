#pragma once
// Pulse schedule from the pulse-volume balance (paper Eqs. 2–4; DESIGN.md §4), SI units.
//   π r² w0 = t_p Q / (N η)      (Eq. 2)
//   l² w0  = t_tot Q / (N η)     (Eq. 3),   t_tot = t_p + t_f   (Eq. 4)
// With τ fixed (so r/l fixed), giving either the pillar radius r or the pulse period t_tot fixes the rest.
#include <optional>

namespace chanfrac::model {

struct PumpSetup {
  double rate_m3_per_s;       ///< Q, total pump rate
  double perforations;        ///< N, number of perforations (clusters) taking fluid
  double efficiency;          ///< η, effective perforation rate in (0, 1]
  double initial_aperture_m;  ///< w0, fracture aperture when the pillar is placed
};

struct PulseSchedule {
  double tau;       ///< t_p / t_f
  double r_over_l;  ///< from Eq. 5
  double pillar_radius_m;
  double spacing_m;  ///< l
  double t_p_s;
  double t_f_s;
  double t_tot_s;
};

/// Solve Eqs. 2–5 for the schedule. Exactly one of pillar_radius_m / period_s must be given.
/// Throws std::invalid_argument on non-positive inputs, τ outside (0, tau_max) or both/neither given.
PulseSchedule pulse_schedule(double tau, const PumpSetup& pump, std::optional<double> pillar_radius_m,
                             std::optional<double> period_s);

}  // namespace chanfrac::model
