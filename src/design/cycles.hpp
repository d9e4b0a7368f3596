#pragma once
// One pump cycle of a channel-fracturing schedule: the proppant-laden pulse (t_p) and the clean pulse
// (t_f) at a τ and a pulse period, with the fluid volumes and the proppant mass they carry (issue 18).
//
//   t_p = τ T / (1 + τ), t_f = T / (1 + τ)      (Eq. 4, period T = t_p + t_f)
//   V_slurry = Q t_p, V_clean = Q t_f           (pump rate Q)
//   M = c Q t_p / w0                            (proppant per cycle)
// The mass follows from Eq. 2: each pulse builds N η pillars of volume π r² w0 = t_p Q / (N η), and a
// pillar holds c π r² of proppant (c, the table's areal concentration over the pillar footprint), so the
// cycle carries N η c π r² = c Q t_p / w0; the implied slurry loading is c / w0.
#include <string>
#include <vector>

namespace chanfrac::design {

struct PumpCycle {
  std::string label;  ///< "pumped", "recommended"
  double tau = 0.0;
  double t_p_s = 0.0, t_f_s = 0.0;
  double slurry_m3 = 0.0, clean_m3 = 0.0;
  double proppant_kg = 0.0;
};

/// The cycle at τ over period T [s] with pump rate Q [m³/s], concentration c [kg/m²], initial aperture
/// w0 [m] (header). Throws std::invalid_argument unless every input is > 0 and finite.
PumpCycle pump_cycle(const std::string& label, double tau, double period_s, double rate_m3_per_s,
                     double concentration_kg_m2, double initial_aperture_m);

/// One stage row of the pump schedule: a cycle's proppant-laden pulse or its clean pulse. The one form
/// every output prints (text, JSON `pump_stages`, `--format stages`, the report's schedule table).
struct PumpStage {
  std::string cycle;  ///< the cycle's label ("pumped", "recommended")
  double tau = 0.0;
  std::string pulse;  ///< "proppant" (t_p, slurry) or "clean" (t_f, clean fluid)
  double duration_s = 0.0;
  double volume_m3 = 0.0;
  double proppant_kg = 0.0;  ///< 0 for the clean pulse
};

/// The stage rows of the cycles, in order: each cycle's proppant pulse, then its clean pulse.
std::vector<PumpStage> pump_stages(const std::vector<PumpCycle>& cycles);

}  // namespace chanfrac::design
