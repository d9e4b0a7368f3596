// Eqs. 5–7, 11, 12 of the paper: closed forms, limits and invariants (DESIGN.md §4).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "closed_form.hpp"
#include "expect_invalid.hpp"
#include "model/conductivity.hpp"
#include "model/gsl.hpp"

namespace m = chanfrac::model;
using chanfrac::test::check_invalid;
using chanfrac::test::k0_closed;

namespace {
constexpr double pi = std::numbers::pi;

double rel_diff(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

std::vector<double> log_space(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo * std::pow(hi / lo, i / double(n - 1)));
  return v;
}
}  // namespace

TEST_CASE("Eq. 5: tau <-> r/l") {
  // π(r/l)² = 1/2 means the pillar takes half the cell, so t_p = t_f.
  CHECK(m::tau_from_r_over_l(std::sqrt(1.0 / (2.0 * pi))) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(m::r_over_l_from_tau(1.0) == doctest::Approx(std::sqrt(1.0 / (2.0 * pi))).epsilon(1e-15));
  CHECK(m::tau_max == doctest::Approx(pi / (4.0 - pi)).epsilon(1e-15));
  // r/l → 1/2 drives τ to tau_max from below.
  CHECK(m::tau_from_r_over_l(0.5 - 1e-9) < m::tau_max);
  CHECK(m::tau_from_r_over_l(0.5 - 1e-9) == doctest::Approx(m::tau_max).epsilon(1e-7));
  for (double x : log_space(1e-4, 0.4999, 60)) {
    const double tau = m::tau_from_r_over_l(x);
    CHECK(tau > 0.0);
    CHECK(tau < m::tau_max);
    CHECK(rel_diff(m::r_over_l_from_tau(tau), x) < 1e-14);
  }
  for (double tau : log_space(1e-6, 3.65, 60)) {
    CHECK(rel_diff(m::tau_from_r_over_l(m::r_over_l_from_tau(tau)), tau) < 1e-13);
  }
}

TEST_CASE("Eq. 5: bounds are errors that name the value and the range") {
  check_invalid([] { m::tau_from_r_over_l(0.5); }, {"r/l", "0.5", "(0, 0.5)"});
  check_invalid([] { m::tau_from_r_over_l(0.0); }, {"r/l", "= 0 ", "(0, 0.5)"});
  check_invalid([] { m::tau_from_r_over_l(-0.1); }, {"-0.1"});
  check_invalid([] { m::tau_from_r_over_l(std::nan("")); }, {"nan"});
  check_invalid([] { m::r_over_l_from_tau(3.7); }, {"tau", "3.7", "(0, 3.659"});
  check_invalid([] { m::r_over_l_from_tau(m::tau_max); }, {"tau"});
  check_invalid([] { m::r_over_l_from_tau(0.0); }, {"tau", "= 0 "});
}

TEST_CASE("Eqs. 6 and 7: Kozeny-Carman and parallel plates") {
  // d = 1 mm, φ = 1/2: k_p = 1e-6 · (1/8) / (180 · 1/4) = 1e-6 / 360.
  CHECK(m::pillar_permeability(1e-3, 0.5) == doctest::Approx(1e-6 / 360.0).epsilon(1e-15));
  // Quadratic in d_ave.
  CHECK(m::pillar_permeability(2e-3, 0.3) == doctest::Approx(4.0 * m::pillar_permeability(1e-3, 0.3)));
  // Increasing in porosity.
  double prev = 0.0;
  for (double phi = 0.05; phi < 0.99; phi += 0.05) {
    const double k = m::pillar_permeability(1e-3, phi);
    CHECK(k > prev);
    prev = k;
  }
  // w = 3 mm: 9e-6 / 12.
  CHECK(m::channel_permeability(3e-3) == doctest::Approx(7.5e-7).epsilon(1e-15));

  check_invalid([] { m::pillar_permeability(1e-3, 1.0); }, {"porosity", "= 1 ", "(0, 1)"});
  check_invalid([] { m::pillar_permeability(1e-3, 0.0); }, {"porosity", "(0, 1)"});
  check_invalid([] { m::pillar_permeability(1e-3, 1.2); }, {"1.2"});
  check_invalid([] { m::pillar_permeability(0.0, 0.3); }, {"d_ave", "(0, inf)"});
  check_invalid([] { m::pillar_permeability(-1e-3, 0.3); }, {"d_ave", "-0.001"});
  check_invalid([] { m::channel_permeability(0.0); }, {"aperture", "(0, inf)"});
  check_invalid([] { m::channel_permeability(-2e-3); }, {"aperture", "-0.002"});
}

TEST_CASE("conventional reference: K_conv = k_p(phi) w (Kozeny-Carman over the layer)") {
  // φ = 0.5, d = 1 mm: k_p = 1e-6 · 0.125 / (180 · 0.25) = 1e-6/360 m²; w = 3 mm ⇒ K = 3e-3 · 1e-6/360.
  CHECK(m::conventional_conductivity(0.5, 3e-3, 1e-3) == doctest::Approx(3e-9 / 360.0).epsilon(1e-15));
  // Linear in w, d² in d_ave.
  CHECK(m::conventional_conductivity(0.35, 2e-3, 0.6e-3) ==
        doctest::Approx(2.0 * m::conventional_conductivity(0.35, 1e-3, 0.6e-3)).epsilon(1e-15));
  CHECK(m::conventional_conductivity(0.35, 2e-3, 1.2e-3) ==
        doctest::Approx(4.0 * m::conventional_conductivity(0.35, 2e-3, 0.6e-3)).epsilon(1e-15));
  check_invalid([] { m::conventional_conductivity(0.3, 0.0, 1e-3); }, {"aperture", "= 0 "});
  check_invalid([] { m::conventional_conductivity(1.0, 1e-3, 1e-3); }, {"porosity"});
}

TEST_CASE("Eq. 11 closed form: the oracle itself") {
  // b = 0 (k_p = k_f) gives k_f exactly.
  CHECK(k0_closed(2.0, 2.0, 0.3, 1.0) == doctest::Approx(2.0).epsilon(1e-15));
  // The series used near β = 0 and β = 1 agree with the formulas where both are accurate.
  using namespace chanfrac::test;
  for (double beta : {-3e-3, -1e-3, -3e-4, 3e-4, 1e-3, 3e-3}) {
    CHECK(rel_diff(G_series(beta), G_formula(beta)) < 1e-12);
  }
  for (double e : {-3e-5, -1e-5, 1e-5, 3e-5}) CHECK(rel_diff(F_series(1.0 - e), F_formula(1.0 - e)) < 1e-12);
  // β → 0 reaches C = 1/a, i.e. ∫ cos θ dθ / a.
  CHECK(G_series(0.0) == 1.0);
  // Independent of r at fixed r/l (r from 1 µm to 1 m).
  for (double ratio : {0.05, 0.25, 0.45}) {
    for (double kappa : {1e-4, 0.3, 7.0}) {
      const double ref = k0_closed(kappa, 1.0, ratio * 1e-3, 1e-3);
      for (double r : log_space(1e-6, 1.0, 13)) {
        CHECK(rel_diff(k0_closed(kappa, 1.0, r, r / ratio), ref) < 1e-13);
      }
    }
  }
}

TEST_CASE("Eq. 11: GSL quadrature matches the closed form over a sweep") {
  // 33 κ = k_p/k_f values over 1e-6 … 1e3 times 15 r/l over 0.01 … 0.499, at two scales of k_f.
  int n = 0;
  double worst = 0.0;
  for (double kappa : log_space(1e-6, 1e3, 33)) {
    for (double ratio : log_space(0.01, 0.499, 15)) {
      for (double k_f : {1e-12, 7.5e-7}) {
        const double k_p = kappa * k_f;
        const double got = m::fracture_permeability(k_p, k_f, ratio);
        const double l = 1e-2;
        const double want = k0_closed(k_p, k_f, ratio * l, l);
        const double d = rel_diff(got, want);
        worst = std::max(worst, d);
        INFO("kappa = ", kappa, ", r/l = ", ratio, ", k_f = ", k_f);
        CHECK(d < 1e-10);
        ++n;
      }
    }
  }
  MESSAGE("sweep: ", n, " combinations, worst relative difference ", worst);
  CHECK(n == 33 * 15 * 2);
}

TEST_CASE("Eq. 11: the paper's strip integral in plain y agrees (no substitution)") {
  // Direct QAGS of ∫₀^r 2 k_p k_f / (k_p l + 2 (k_f − k_p) √(r² − y²)) dy in metres, where plain y is
  // well behaved (κ not tiny): checks the y = r sin θ substitution the implementation uses.
  const double r = 5e-3;
  for (double kappa : {1e-3, 0.2, 0.9, 3.0, 50.0}) {
    for (double ratio : {0.05, 0.25, 0.45}) {
      const double l = r / ratio, k_f = 1e-9, k_p = kappa * k_f;
      const auto strip = [=](double y) {
        return 2.0 * k_p * k_f / (k_p * l + 2.0 * (k_f - k_p) * std::sqrt((r - y) * (r + y)));
      };
      chanfrac::model::gsl::QuadratureTolerance tol;
      tol.rel = 1e-10;
      const double direct =
          chanfrac::model::gsl::integrate_qags(strip, 0.0, r, tol).value + k_f * (1.0 - 2.0 * ratio);
      INFO("kappa = ", kappa, ", r/l = ", ratio);
      CHECK(rel_diff(m::fracture_permeability(k_p, k_f, ratio), direct) < 1e-9);
    }
  }
}

TEST_CASE("Eq. 11: DESIGN.md section 4 limits") {
  SUBCASE("k_p = k_f gives k_f exactly") {
    for (double ratio : {0.01, 0.2, 0.4999}) CHECK(m::fracture_permeability(3e-9, 3e-9, ratio) == 3e-9);
  }
  SUBCASE("r/l -> 0 gives k_f, with |k_0 - k_f| <= 2 (r/l) k_f") {
    for (double kappa : {1e-3, 0.5, 20.0}) {
      double prev = INFINITY;
      for (double ratio : {1e-2, 1e-4, 1e-6}) {
        const double err = std::abs(m::fracture_permeability(kappa, 1.0, ratio) - 1.0);
        CHECK(err <= 2.0 * ratio * std::max(1.0, 1.0 / (1.0 - 2.0 * ratio)));
        CHECK(err < prev);
        prev = err;
      }
      CHECK(prev < 1e-5);
    }
  }
  SUBCASE("k_p -> 0 gives k_f (1 - 2 r/l), exactly at k_p = 0") {
    for (double ratio : {0.05, 0.3, 0.49}) {
      const double limit = 1.0 - 2.0 * ratio;
      CHECK(m::fracture_permeability(0.0, 1.0, ratio) == limit);
      double prev = INFINITY;
      for (double kappa : {1e-4, 1e-6, 1e-8, 1e-10}) {
        const double excess = m::fracture_permeability(kappa, 1.0, ratio) - limit;
        CHECK(excess > 0.0);
        CHECK(excess < prev / 50.0);  // O(κ): two decades of κ take it down two decades
        prev = excess;
      }
    }
  }
  SUBCASE("increasing in k_p and in k_f") {
    for (double ratio : {0.02, 0.2, 0.45}) {
      const std::vector<double> ks = log_space(1e-6, 1e3, 40);
      double prev = 0.0;
      for (double k_p : ks) {
        const double k0 = m::fracture_permeability(k_p, 1.0, ratio);
        CHECK(k0 > prev);
        prev = k0;
      }
      prev = 0.0;
      for (double k_f : ks) {
        const double k0 = m::fracture_permeability(1.0, k_f, ratio);
        CHECK(k0 > prev);
        prev = k0;
      }
    }
  }
  SUBCASE("more pillar area moves k_0 from k_f towards k_p: monotone in r/l") {
    // dk_0/d(r/l) = k_f (−2 + 2I + 2 (r/l) dI/d(r/l)): negative for k_p < k_f (I < 1, I decreasing).
    for (double kappa : {1e-4, 0.3, 0.99, 1.01, 4.0, 300.0}) {
      double prev = m::fracture_permeability(kappa, 1.0, 0.005);
      for (double ratio = 0.025; ratio < 0.5; ratio += 0.02) {
        const double k0 = m::fracture_permeability(kappa, 1.0, ratio);
        INFO("kappa = ", kappa, ", r/l = ", ratio);
        CHECK((kappa < 1.0 ? k0 < prev : k0 > prev));
        prev = k0;
      }
    }
  }
  SUBCASE("bounded by the two permeabilities, homogeneous of degree one") {
    for (double kappa : {1e-5, 0.1, 0.9, 1.1, 10.0, 1e3}) {
      for (double ratio : {0.03, 0.3, 0.49}) {
        const double k0 = m::fracture_permeability(kappa, 1.0, ratio);
        CHECK(k0 >= std::min(kappa, 1.0));
        CHECK(k0 <= std::max(kappa, 1.0));
        CHECK(rel_diff(m::fracture_permeability(kappa * 1e-10, 1e-10, ratio), k0 * 1e-10) < 1e-12);
      }
    }
  }
}

TEST_CASE("Eq. 11: argument errors") {
  check_invalid([] { m::fracture_permeability(-1.0, 1.0, 0.2); }, {"k_p", "-1", "[0, inf)"});
  check_invalid([] { m::fracture_permeability(1.0, 0.0, 0.2); }, {"k_f", "(0, inf)"});
  check_invalid([] { m::fracture_permeability(1.0, 1.0, 0.5); }, {"r/l", "0.5", "(0, 0.5)"});
}

TEST_CASE("Eqs. 6, 7, 11, 12 chained; lambda") {
  const double phi = 0.35, w = 2.5e-3, d = 0.9e-3, ratio = 0.3;
  const m::Conductivity c = m::evaluate(phi, w, d, ratio);
  CHECK(c.k_p == m::pillar_permeability(d, phi));
  CHECK(c.k_f == m::channel_permeability(w));
  CHECK(c.k_0 == m::fracture_permeability(c.k_p, c.k_f, ratio));
  CHECK(c.K == doctest::Approx(c.k_0 * w).epsilon(1e-15));
  CHECK(m::conductivity(2.0, 3.0) == 6.0);
  CHECK(m::lambda_ratio(32e9, 40e6) == doctest::Approx(800.0));
  check_invalid([] { m::lambda_ratio(32e9, 0.0); }, {"stress", "(0, inf)"});
  check_invalid([] { m::evaluate(0.35, 0.0, 1e-3, 0.3); }, {"aperture"});
}
