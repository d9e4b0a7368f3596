// One pump cycle (cycles.hpp).
#include "design/cycles.hpp"

#include "model/require.hpp"

namespace chanfrac::design {

PumpCycle pump_cycle(const std::string& label, double tau, double period_s, double rate_m3_per_s,
                     double concentration_kg_m2, double initial_aperture_m) {
  using model::detail::require_positive;
  require_positive("time ratio tau", tau);
  require_positive("pulse period [s]", period_s);
  require_positive("pump rate [m3/s]", rate_m3_per_s);
  require_positive("proppant concentration [kg/m2]", concentration_kg_m2);
  require_positive("initial aperture w0 [m]", initial_aperture_m);
  PumpCycle c;
  c.label = label;
  c.tau = tau;
  c.t_p_s = tau * period_s / (1.0 + tau);
  c.t_f_s = period_s / (1.0 + tau);
  c.slurry_m3 = rate_m3_per_s * c.t_p_s;
  c.clean_m3 = rate_m3_per_s * c.t_f_s;
  c.proppant_kg = concentration_kg_m2 * c.slurry_m3 / initial_aperture_m;
  return c;
}

std::vector<PumpStage> pump_stages(const std::vector<PumpCycle>& cycles) {
  std::vector<PumpStage> out;
  for (const PumpCycle& c : cycles) {
    out.push_back({c.label, c.tau, "proppant", c.t_p_s, c.slurry_m3, c.proppant_kg});
    out.push_back({c.label, c.tau, "clean", c.t_f_s, c.clean_m3, 0.0});
  }
  return out;
}

}  // namespace chanfrac::design
