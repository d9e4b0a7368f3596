// The GSL wrapper of the model library: results, error mapping, exceptions across the C boundary.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "model/gsl.hpp"

namespace g = chanfrac::model::gsl;

TEST_CASE("qags integrates smooth and endpoint-singular integrands") {
  const g::Integral a = g::integrate_qags([](double x) { return std::cos(x); }, 0.0, std::numbers::pi / 2);
  CHECK(a.value == doctest::Approx(1.0).epsilon(1e-13));
  CHECK(a.abs_error < 1e-11);
  // √(1 − x²) has the same square-root cusp as the Eq. 11 integrand: ∫₀¹ = π/4.
  const g::Integral b = g::integrate_qags([](double x) { return std::sqrt((1 - x) * (1 + x)); }, 0.0, 1.0);
  CHECK(b.value == doctest::Approx(std::numbers::pi / 4).epsilon(1e-12));
  // 1/√x: integrable singularity, ∫₀¹ = 2.
  const g::Integral c = g::integrate_qags([](double x) { return 1.0 / std::sqrt(x); }, 0.0, 1.0);
  CHECK(c.value == doctest::Approx(2.0).epsilon(1e-11));
  CHECK(c.intervals > 1);
}

TEST_CASE("a GSL failure becomes gsl::Error carrying the status") {
  g::QuadratureTolerance tight;
  tight.max_intervals = 2;
  try {
    g::integrate_qags([](double x) { return std::sin(1000.0 * x); }, 0.0, 1.0, tight);
    FAIL_CHECK("no gsl::Error");
  } catch (const g::Error& e) {
    CHECK(e.status() != 0);
    CHECK(std::string(e.what()).find("gsl_integration_qags") != std::string::npos);
  }
  CHECK_NOTHROW(g::check(0, "ok"));
  CHECK_THROWS_AS(g::check(1, "x"), g::Error);
}

TEST_CASE("integrand exceptions and non-finite values do not cross GSL") {
  int calls = 0;
  CHECK_THROWS_WITH_AS(g::integrate_qags(
                           [&calls](double x) -> double {
                             ++calls;
                             if (x > 0.5) throw std::domain_error("boom");
                             return x;
                           },
                           0.0, 1.0),
                       "boom", std::domain_error);
  CHECK(calls > 0);
  CHECK_THROWS_AS(g::integrate_qags([](double) { return std::numeric_limits<double>::infinity(); }, 0.0, 1.0),
                  g::Error);
}

TEST_CASE("brent_root: closed-form roots, unbracketed and failing functions become exceptions") {
  CHECK(g::brent_root([](double x) { return x * x - 2.0; }, 0.0, 2.0, 1e-12) ==
        doctest::Approx(std::sqrt(2.0)).epsilon(1e-11));
  CHECK(g::brent_root([](double x) { return std::cos(x); }, 2.0, 1.0, 1e-12) ==  // ends in either order
        doctest::Approx(std::numbers::pi / 2).epsilon(1e-11));
  try {
    g::brent_root([](double x) { return x * x + 1.0; }, -1.0, 1.0, 1e-10);
    FAIL_CHECK("no gsl::Error for an unbracketed root");
  } catch (const g::Error& e) {
    CHECK(std::string(e.what()).find("gsl_root_fsolver_set") != std::string::npos);
  }
  CHECK_THROWS_AS(g::brent_root(
                      [](double x) -> double {
                        if (x > 0.3) throw std::domain_error("outside");
                        return x - 0.5;
                      },
                      0.0, 1.0, 1e-10),
                  std::domain_error);
  CHECK_THROWS_AS(g::brent_root([](double x) { return x < 0.7 ? -1.0 : std::nan(""); }, 0.0, 1.0, 1e-10),
                  g::Error);
}

TEST_CASE("SobolSequence: GSL's Sobol points in [0, 1), first point the cube's centre") {
  g::SobolSequence q(3);
  CHECK(q.dims() == 3);
  double p[3];
  q.next(p);
  for (const double v : p) CHECK(v == 0.5);  // the first Sobol point of GSL's generator
  for (int i = 0; i < 100; ++i) {
    q.next(p);
    for (const double v : p) {
      CHECK(v >= 0.0);
      CHECK(v < 1.0);
    }
  }
  CHECK_THROWS_AS(g::SobolSequence(0), g::Error);
  CHECK_THROWS_AS(g::SobolSequence(41), g::Error);
}
