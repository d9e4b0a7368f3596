// Sobol indices: the Ishigami function against its closed-form indices, an additive model, NaN rows.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>

#include "report/sobol.hpp"

using chanfrac::report::sobol_indices;
using chanfrac::report::UnitModel;

namespace {

constexpr double pi = std::numbers::pi;

/// E[x^n] for x uniform on [−π, π] and even n: (1/2π) ∫ x^n dx = π^n / (n + 1).
double moment(int n) { return std::pow(pi, n) / (n + 1); }

}  // namespace

TEST_CASE("Ishigami (a = 7, b = 0.1): first-order and total indices within 0.02 of the closed form") {
  const double a = 7.0, b = 0.1;
  // f = sin x1 (1 + b x3⁴) + a sin² x2, x_i ~ U(−π, π). With E[sin²] = 1/2, E[sin⁴] = 3/8:
  //   V(a sin² x2)           = a² (3/8 − 1/4)                     = V2
  //   V(E[f | x1])           = ½ (1 + b E[x⁴])²                   = V1
  //   V(E[f | x3])           = 0 (E[sin x1] = 0)                  = V3
  //   V(sin x1 (1 + b x3⁴))  = ½ (1 + 2b E[x⁴] + b² E[x⁸])        = V1 + V13
  const double V2 = a * a * (3.0 / 8.0 - 0.25);
  const double V1 = 0.5 * std::pow(1.0 + b * moment(4), 2);
  const double V13 = 0.5 * (1.0 + 2.0 * b * moment(4) + b * b * moment(8)) - V1;
  const double V = V1 + V2 + V13;
  const double S[3] = {V1 / V, V2 / V, 0.0};
  const double ST[3] = {(V1 + V13) / V, V2 / V, V13 / V};
  // The closed form reproduces the literature values (Saltelli et al. 2008, §4.6) to 4 digits.
  CHECK(S[0] == doctest::Approx(0.3139).epsilon(1e-3));
  CHECK(ST[2] == doctest::Approx(0.2437).epsilon(1e-3));

  const UnitModel ishigami = [a, b](std::span<const double> u) {
    const double x1 = -pi + 2.0 * pi * u[0], x2 = -pi + 2.0 * pi * u[1], x3 = -pi + 2.0 * pi * u[2];
    return std::sin(x1) + a * std::sin(x2) * std::sin(x2) + b * std::pow(x3, 4) * std::sin(x1);
  };
  const auto r = sobol_indices(ishigami, 3, 8192, 0.02);
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(std::abs(r.at_2n.first_order[i] - S[i]) < 0.02);
    CHECK(std::abs(r.at_2n.total[i] - ST[i]) < 0.02);
  }
  CHECK(r.at_2n.variance == doctest::Approx(V).epsilon(0.02));
  CHECK(r.at_2n.mean == doctest::Approx(a / 2.0).epsilon(0.02));
  CHECK(r.converged);
  CHECK(r.max_change < 0.02);
  CHECK(r.evaluations == 2 * 8192 * 5);
  CHECK(r.at_n.samples == 8192);
  CHECK(r.at_2n.samples == 16384);
  MESSAGE("Ishigami N=8192: S = ", r.at_2n.first_order[0], ", ", r.at_2n.first_order[1], ", ",
          r.at_2n.first_order[2], "; ST = ", r.at_2n.total[0], ", ", r.at_2n.total[1], ", ", r.at_2n.total[2],
          "; change N→2N ", r.max_change);
}

TEST_CASE("additive model: S_i = ST_i = c_i² / Σ c_j² and the indices sum to 1") {
  const double c[3] = {1.0, 2.0, 0.5};
  const UnitModel f = [&c](std::span<const double> u) { return c[0] * u[0] + c[1] * u[1] + c[2] * u[2]; };
  const auto r = sobol_indices(f, 3, 1024, 0.01);
  const double sum = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  double total = 0.0;
  for (int i = 0; i < 3; ++i) {
    CHECK(r.at_2n.first_order[i] == doctest::Approx(c[i] * c[i] / sum).epsilon(0.01));
    CHECK(r.at_2n.total[i] == doctest::Approx(c[i] * c[i] / sum).epsilon(0.01));
    total += r.at_2n.first_order[i];
  }
  CHECK(total == doctest::Approx(1.0).epsilon(0.01));
  CHECK(r.at_2n.dropped == 0);
}

TEST_CASE("rows with a NaN model value are dropped and counted; the rest still estimate") {
  const UnitModel f = [](std::span<const double> u) {
    if (u[0] > 0.9) return std::numeric_limits<double>::quiet_NaN();
    return u[0] + 2.0 * u[1];
  };
  const auto r = sobol_indices(f, 2, 256, 0.1);
  CHECK(r.at_2n.dropped > 0);
  CHECK(r.at_2n.dropped < r.at_2n.samples / 2);
  CHECK(r.at_2n.total[1] > r.at_2n.total[0]);
}

TEST_CASE("bad arguments and a constant model throw") {
  const UnitModel one = [](std::span<const double> u) { return u[0]; };
  CHECK_THROWS_AS(sobol_indices(one, 0, 64, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(sobol_indices(one, 21, 64, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(sobol_indices(one, 1, 4, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(sobol_indices(one, 1, 64, 0.0), std::invalid_argument);
  const UnitModel constant = [](std::span<const double>) { return 3.0; };
  CHECK_THROWS_AS(sobol_indices(constant, 2, 64, 0.1), std::runtime_error);
}
