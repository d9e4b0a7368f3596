// Pump cycles (design/cycles.hpp): Eq. 4's split, the volumes and the proppant mass c Q t_p / w0, checked
// against Eq. 2's pillar count, and the cycles design_well builds for a Shengli-like well.
#include <doctest/doctest.h>

#include <numbers>
#include <stdexcept>
#include <vector>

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

TEST_CASE("stage rows: each cycle's proppant pulse (t_p, slurry, its proppant), then its clean pulse") {
  const double Q = 5.5 / 60.0, T = 231.6, c = 8.0, w0 = 6e-3;
  const std::vector<design::PumpCycle> cycles{design::pump_cycle("pumped", 1.12, T, Q, c, w0),
                                              design::pump_cycle("recommended", 1.4, T, Q, c, w0)};
  const auto rows = design::pump_stages(cycles);
  REQUIRE(rows.size() == 4);
  for (std::size_t k = 0; k < 2; ++k) {
    const design::PumpCycle& cy = cycles[k];
    const design::PumpStage& p = rows[2 * k];
    const design::PumpStage& f = rows[2 * k + 1];
    CHECK(p.cycle == cy.label);
    CHECK(f.cycle == cy.label);
    CHECK(p.pulse == "proppant");
    CHECK(f.pulse == "clean");
    CHECK(p.tau == cy.tau);
    CHECK(p.duration_s == cy.t_p_s);
    CHECK(f.duration_s == cy.t_f_s);
    CHECK(p.duration_s + f.duration_s == doctest::Approx(T));
    CHECK(p.volume_m3 == doctest::Approx(Q * cy.t_p_s));
    CHECK(f.volume_m3 == doctest::Approx(Q * cy.t_f_s));
    CHECK(p.proppant_kg == doctest::Approx(c * Q * cy.t_p_s / w0));  // Eq. 2: c Q t_p / w0
    CHECK(f.proppant_kg == 0.0);
  }
  CHECK(design::pump_stages({}).empty());
}
