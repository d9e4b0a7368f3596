// Pump cycles (design/cycles.hpp): Eq. 4's split, the volumes and the proppant mass c Q t_p / w0, checked
// against Eq. 2's pillar count, and the cycles design_well builds for a Shengli-like well.
#include <doctest/doctest.h>

#include <numbers>
#include <stdexcept>

#include "design/cycles.hpp"
#include "model/pulse.hpp"

using namespace chanfrac;

TEST_CASE("cycle: Eq. 4 split, volumes, and the mass of the N eta pillars of Eq. 2") {
  const double Q = 6.0 / 60.0, T = 240.0, c = 8.0, w0 = 6e-3, tau = 1.25;
  const design::PumpCycle p = design::pump_cycle("x", tau, T, Q, c, w0);
  CHECK(p.t_p_s == doctest::Approx(tau * T / (1 + tau)));
  CHECK(p.t_f_s == doctest::Approx(T / (1 + tau)));
  CHECK(p.t_p_s / p.t_f_s == doctest::Approx(tau));
  CHECK(p.slurry_m3 + p.clean_m3 == doctest::Approx(Q * T));
  // Eq. 2 through the model's schedule: N η pillars of radius r, each holding c π r².
  const model::PumpSetup pump{Q, 20, 0.8, w0};
  const model::PulseSchedule s = model::pulse_schedule(tau, pump, std::nullopt, T);
  const double pillars = 20 * 0.8;
  CHECK(p.proppant_kg ==
        doctest::Approx(pillars * c * std::numbers::pi * s.pillar_radius_m * s.pillar_radius_m));
  CHECK_THROWS_AS(design::pump_cycle("x", tau, T, 0.0, c, w0), std::invalid_argument);
}
