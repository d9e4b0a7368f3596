// Pulse schedule (paper Eqs. 2–5): hand-derivable cases and the balance equations on the result.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "expect_invalid.hpp"
#include "model/conductivity.hpp"
#include "model/pulse.hpp"

namespace m = chanfrac::model;
using chanfrac::test::check_invalid;

namespace {
constexpr double pi = std::numbers::pi;

// Q/(Nη) = 0.06 / (6 · 0.5) = 0.02 m³/s per effective perforation; w0 = 6 mm.
const m::PumpSetup pump{
    .rate_m3_per_s = 0.06, .perforations = 6, .efficiency = 0.5, .initial_aperture_m = 6e-3};
constexpr double q = 0.02;

void check_balances(const m::PulseSchedule& s, const m::PumpSetup& p) {
  const double qq = p.rate_m3_per_s / (p.perforations * p.efficiency);
  const double w0 = p.initial_aperture_m;
  CHECK(pi * s.pillar_radius_m * s.pillar_radius_m * w0 ==
        doctest::Approx(s.t_p_s * qq).epsilon(1e-13));                                      // Eq. 2
  CHECK(s.spacing_m * s.spacing_m * w0 == doctest::Approx(s.t_tot_s * qq).epsilon(1e-13));  // Eq. 3
  CHECK(s.t_tot_s == doctest::Approx(s.t_p_s + s.t_f_s).epsilon(1e-13));                    // Eq. 4
  CHECK(s.t_p_s / s.t_f_s == doctest::Approx(s.tau).epsilon(1e-13));                        // Eq. 5
  CHECK(s.pillar_radius_m / s.spacing_m == doctest::Approx(s.r_over_l).epsilon(1e-13));
  CHECK(m::tau_from_r_over_l(s.r_over_l) == doctest::Approx(s.tau).epsilon(1e-13));
}
}  // namespace

TEST_CASE("pulse schedule from the period, by hand") {
  // τ = 1 ⇒ t_p = t_f = t_tot/2; l² = t_tot q / w0 = 30 · 0.02 / 0.006 = 100 m²; r = l/√(2π).
  const m::PulseSchedule s = m::pulse_schedule(1.0, pump, std::nullopt, 30.0);
  CHECK(s.t_tot_s == 30.0);
  CHECK(s.t_p_s == doctest::Approx(15.0).epsilon(1e-14));
  CHECK(s.t_f_s == doctest::Approx(15.0).epsilon(1e-14));
  CHECK(s.spacing_m == doctest::Approx(10.0).epsilon(1e-14));
  CHECK(s.pillar_radius_m == doctest::Approx(10.0 / std::sqrt(2.0 * pi)).epsilon(1e-14));
  check_balances(s, pump);
}

TEST_CASE("pulse schedule from the pillar radius, by hand") {
  // τ = 1, r = 1 m: t_p = π r² w0 / q = 0.3π s; l = r √(2π); t_tot = l² w0 / q = 0.6π s.
  const m::PulseSchedule s = m::pulse_schedule(1.0, pump, 1.0, std::nullopt);
  CHECK(s.t_p_s == doctest::Approx(0.3 * pi).epsilon(1e-14));
  CHECK(s.t_tot_s == doctest::Approx(0.6 * pi).epsilon(1e-14));
  CHECK(s.t_f_s == doctest::Approx(0.3 * pi).epsilon(1e-14));
  CHECK(s.spacing_m == doctest::Approx(std::sqrt(2.0 * pi)).epsilon(1e-14));
  check_balances(s, pump);
  CHECK(q == doctest::Approx(pump.rate_m3_per_s / (pump.perforations * pump.efficiency)));
}

TEST_CASE("pulse schedule: both branches agree and satisfy Eqs. 2-5 over a range of tau") {
  for (double tau : {0.03, 0.3, 0.75, 1.12, 2.5, 3.6}) {
    const m::PulseSchedule from_r = m::pulse_schedule(tau, pump, 2.5e-3, std::nullopt);
    check_balances(from_r, pump);
    const m::PulseSchedule from_t = m::pulse_schedule(tau, pump, std::nullopt, from_r.t_tot_s);
    check_balances(from_t, pump);
    CHECK(from_t.pillar_radius_m == doctest::Approx(2.5e-3).epsilon(1e-13));
    CHECK(from_t.t_p_s == doctest::Approx(from_r.t_p_s).epsilon(1e-13));
  }
  // Doubling the pump rate halves the times at fixed geometry.
  m::PumpSetup fast = pump;
  fast.rate_m3_per_s *= 2.0;
  const m::PulseSchedule a = m::pulse_schedule(0.8, pump, 3e-3, std::nullopt);
  const m::PulseSchedule b = m::pulse_schedule(0.8, fast, 3e-3, std::nullopt);
  CHECK(b.t_tot_s == doctest::Approx(a.t_tot_s / 2.0).epsilon(1e-14));
}

TEST_CASE("pulse schedule: bad input") {
  check_invalid([] { m::pulse_schedule(1.0, pump, 1.0, 30.0); }, {"exactly one", "both"});
  check_invalid([] { m::pulse_schedule(1.0, pump, std::nullopt, std::nullopt); }, {"exactly one", "neither"});
  check_invalid([] { m::pulse_schedule(4.0, pump, 1.0, std::nullopt); }, {"tau", "= 4 ", "(0, 3.659"});
  check_invalid([] { m::pulse_schedule(0.0, pump, 1.0, std::nullopt); }, {"tau"});
  m::PumpSetup p = pump;
  p.efficiency = 1.5;
  check_invalid([&] { m::pulse_schedule(1.0, p, 1.0, std::nullopt); }, {"efficiency", "1.5", "(0, 1]"});
  p = pump;
  p.rate_m3_per_s = 0.0;
  check_invalid([&] { m::pulse_schedule(1.0, p, 1.0, std::nullopt); }, {"pump rate", "(0, inf)"});
  p = pump;
  p.perforations = -2;
  check_invalid([&] { m::pulse_schedule(1.0, p, 1.0, std::nullopt); }, {"perforations", "-2"});
  p = pump;
  p.initial_aperture_m = 0.0;
  check_invalid([&] { m::pulse_schedule(1.0, p, 1.0, std::nullopt); }, {"initial aperture"});
  check_invalid([] { m::pulse_schedule(1.0, pump, -1.0, std::nullopt); }, {"pillar radius", "-1"});
  check_invalid([] { m::pulse_schedule(1.0, pump, std::nullopt, 0.0); }, {"period"});
}
