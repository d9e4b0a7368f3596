// Production uplift (src/design/production.hpp): F_CD, the Cinco-Ley & Samaniego effective wellbore
// radius against its two closed-form limits, folds of increase, half-length from the proppant volume.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "design/production.hpp"

using namespace chanfrac::design;

TEST_CASE("F_CD is K / (k x_f) and rejects non-positive inputs") {
  CHECK(dimensionless_conductivity(3e-12, 1e-14, 150.0) == doctest::Approx(2.0).epsilon(1e-15));
  CHECK_THROWS_AS(dimensionless_conductivity(0.0, 1e-14, 150.0), std::invalid_argument);
  CHECK_THROWS_AS(dimensionless_conductivity(3e-12, -1.0, 150.0), std::invalid_argument);
  CHECK_THROWS_AS(dimensionless_conductivity(3e-12, 1e-14, NAN), std::invalid_argument);
}

TEST_CASE("Cinco-Ley fit: f(1) = 1.65 exactly (u = 0), meets both limits at the ends of its range") {
  CHECK(cinco_ley_f(1.0) == 1.65);
  const double xf = 100.0;
  // Low-conductivity limit r_w' = 0.2807 F_CD x_f at F_CD = 0.1: the fit lies within 10 %.
  const double lo_fit = effective_wellbore_radius(0.1, xf).radius;
  const double lo_lim = effective_wellbore_radius(0.0999999, xf).radius;
  CHECK(effective_wellbore_radius(0.0999999, xf).regime == RadiusRegime::kLowConductivity);
  CHECK(lo_lim == doctest::Approx(0.2807 * 0.0999999 * xf));
  CHECK(std::abs(lo_fit / lo_lim - 1.0) < 0.10);
  // Prats limit x_f / 2 at F_CD = 1000: within 2 %. (With the 0.05 cubic coefficient printed in
  // DESIGN.md §10 the fit gives 0.80 x_f here and 0.0000 x_f at 0.1 — that coefficient is a misprint.)
  const double hi_fit = effective_wellbore_radius(1000.0, xf).radius;
  CHECK(std::abs(hi_fit / (0.5 * xf) - 1.0) < 0.02);
  CHECK(effective_wellbore_radius(1000.1, xf).radius == 0.5 * xf);
  CHECK(effective_wellbore_radius(1000.1, xf).regime == RadiusRegime::kInfinite);
  CHECK_THROWS_AS(cinco_ley_f(0.05), std::invalid_argument);
  CHECK_THROWS_AS(cinco_ley_f(2000.0), std::invalid_argument);
}

TEST_CASE(
    "r_w'/x_f rises with F_CD (the fit is falls by 0.33 % from its maximum near F_CD = 200 to 1000) and "
    "stays near x_f / 2") {
  double prev = 0.0;
  for (double lg = -3.0; lg <= 4.0; lg += 0.01) {
    const double r = effective_wellbore_radius(std::pow(10.0, lg), 1.0).radius;
    CHECK(r >= prev * (1.0 - 4e-3));
    CHECK(r <= 0.5);
    prev = std::max(prev, r);
  }
}

TEST_CASE("folds of increase: 1 for r_w' = r_w, rising with r_w', refused when r_w' nears r_e") {
  const DrainageAssumptions a{.drainage_radius = 400.0, .wellbore_radius = 0.1};
  CHECK(folds_of_increase(0.1, a) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(folds_of_increase(0.05, a) < 1.0);
  CHECK(folds_of_increase(10.0, a) > folds_of_increase(5.0, a));
  // Pseudo-radial flow needs ln(r_e/r_w') > 0.75: r_w' < 400 e^{-0.75} = 188.9 m.
  CHECK_NOTHROW(folds_of_increase(188.0, a));
  CHECK_THROWS_AS(folds_of_increase(189.0, a), std::invalid_argument);
  CHECK_THROWS_AS(
      folds_of_increase(1.0, DrainageAssumptions{.drainage_radius = 0.05, .wellbore_radius = 0.1}),
      std::invalid_argument);
}

TEST_CASE("half-length from the proppant: x_f = V / (2 h w a)") {
  CHECK(half_length_from_proppant(48.0, 30.0, 0.004, 0.5) == doctest::Approx(400.0).epsilon(1e-15));
  // A uniform layer (a = 1) of the same proppant is half as long.
  CHECK(half_length_from_proppant(48.0, 30.0, 0.004, 1.0) == doctest::Approx(200.0).epsilon(1e-15));
  CHECK_THROWS_AS(half_length_from_proppant(48.0, 30.0, 0.004, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(half_length_from_proppant(48.0, 30.0, 0.004, 1.5), std::invalid_argument);
}

TEST_CASE("pore pressure from depth and pressure coefficient; effective closure stress") {
  // 1 g/cm³ (1000 kg/m³) over 1000 m: 9.80665 MPa.
  CHECK(initial_pore_pressure(1000.0, 1000.0) == doctest::Approx(9.80665e6).epsilon(1e-15));
  // Shengli A11-X1 (paper Table 3): mid-depth 3624 m at 1.48 g/cm³ gives 52.6 MPa, above its
  // 50 MPa minimum horizontal stress — the design warns about such a well.
  CHECK(initial_pore_pressure(3624.0, 1480.0) == doctest::Approx(52.597e6).epsilon(1e-4));
  CHECK(effective_closure_stress(50e6, 20e6) == 30e6);
  CHECK_THROWS_AS(effective_closure_stress(50e6, 50e6), std::invalid_argument);
  CHECK_THROWS_AS(effective_closure_stress(50e6, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(initial_pore_pressure(-1.0, 1480.0), std::invalid_argument);
}
