// Periodic elastic half-space (dem_engine/half_space.hpp) against closed forms: Love's square, a
// sinusoidal pressure (Johnson §3), uniform pressure on a disc (Johnson §3.4), grid convergence.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "dem_engine/half_space.hpp"

using namespace chanfrac::dem;

namespace {

constexpr double kE = 32e9, kNu = 0.25;
const double kEStar = kE / (1.0 - kNu * kNu);

HalfSpace make(double side, std::size_t n, HalfSpaceKernel kernel) {
  return HalfSpace({.side = side, .grid = n, .modulus = kE, .poisson = kNu, .kernel = kernel});
}

/// Largest |u_j − u_exact(x_j)| / amplitude for p0 cos(q·x), q = 2π (kx, ky)/l on an n grid.
double sinusoid_error(std::size_t n, long kx, long ky, HalfSpaceKernel kernel) {
  const double l = 0.01, p0 = 1e6;
  const HalfSpace hs = make(l, n, kernel);
  const double h = l / static_cast<double>(n);
  const double qx = 2.0 * std::numbers::pi * static_cast<double>(kx) / l;
  const double qy = 2.0 * std::numbers::pi * static_cast<double>(ky) / l;
  const double amp = 2.0 * p0 / (kEStar * std::hypot(qx, qy));
  std::vector<double> p(n * n), u(n * n);
  for (std::size_t iy = 0; iy < n; ++iy) {
    for (std::size_t ix = 0; ix < n; ++ix) {
      p[iy * n + ix] = p0 * std::cos(qx * static_cast<double>(ix) * h + qy * static_cast<double>(iy) * h);
    }
  }
  hs.displacement(p, u);
  double err = 0.0;
  for (std::size_t j = 0; j < n * n; ++j) err = std::max(err, std::abs(u[j] - amp * p[j] / p0));
  return err / amp;
}

struct DiscResult {
  double computed = 0.0, exact = 0.0;
};

/// Uniform p0 on a disc of radius a = l/16 at the cell centre; pressures weighted by the element's
/// covered area (16 × 16 sub-samples); centre minus edge displacement vs 2 p0 a (1 − 2/π)/E*.
DiscResult disc(std::size_t n, HalfSpaceKernel kernel) {
  const double l = 0.016, a = l / 16.0, p0 = 1e7;
  const HalfSpace hs = make(l, n, kernel);
  const double h = l / static_cast<double>(n);
  std::vector<double> p(n * n, 0.0), u(n * n);
  const std::size_t c = n / 2;  // element c sits on the disc centre
  constexpr int sub = 16;
  for (std::size_t iy = 0; iy < n; ++iy) {
    for (std::size_t ix = 0; ix < n; ++ix) {
      int in = 0;
      for (int sy = 0; sy < sub; ++sy) {
        for (int sx = 0; sx < sub; ++sx) {
          const double x = (static_cast<double>(ix) - static_cast<double>(c) - 0.5 + (sx + 0.5) / sub) * h;
          const double y = (static_cast<double>(iy) - static_cast<double>(c) - 0.5 + (sy + 0.5) / sub) * h;
          in += x * x + y * y < a * a ? 1 : 0;
        }
      }
      p[iy * n + ix] = p0 * in / (sub * sub);
    }
  }
  hs.displacement(p, u);
  const auto edge = c + static_cast<std::size_t>(std::lround(a / h));
  return {u[c * n + c] - u[c * n + edge], 2.0 * p0 * a * (1.0 - 2.0 / std::numbers::pi) / kEStar};
}

}  // namespace

TEST_CASE("plane-strain modulus and input checks") {
  CHECK(plane_strain_modulus(32e9, 0.25) == doctest::Approx(32e9 / 0.9375).epsilon(1e-15));
  CHECK_THROWS_AS(plane_strain_modulus(0.0, 0.25), std::invalid_argument);
  CHECK_THROWS_AS(plane_strain_modulus(1e9, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(make(0.01, 31, HalfSpaceKernel::kLoveElement), std::invalid_argument);
  CHECK_THROWS_AS(make(0.0, 32, HalfSpaceKernel::kLoveElement), std::invalid_argument);
  const HalfSpace hs = make(0.01, 8, HalfSpaceKernel::kLoveElement);
  std::vector<double> p(63), u(64);
  CHECK_THROWS_AS(hs.displacement(p, u), std::invalid_argument);
}

TEST_CASE("Love's square: centre value, symmetry and the Boussinesq far field") {
  const double h = 1e-3;
  // Johnson Eq. 3.25 at the centre: 4 h ln(1 + √2) / (π E*) (the classical 2.24 p b / E*, b = h/2).
  CHECK(
      love_square_displacement(0.0, 0.0, h, kEStar) ==
      doctest::Approx(4.0 * h * std::log(1.0 + std::sqrt(2.0)) / (std::numbers::pi * kEStar)).epsilon(1e-14));
  CHECK(love_square_displacement(0.3 * h, -0.7 * h, h, kEStar) ==
        doctest::Approx(love_square_displacement(-0.7 * h, 0.3 * h, h, kEStar)).epsilon(1e-14));
  // Corner of the square: a quarter of the centre value of a square twice the size.
  CHECK(love_square_displacement(0.5 * h, 0.5 * h, h, kEStar) ==
        doctest::Approx(0.25 * love_square_displacement(0.0, 0.0, 2.0 * h, kEStar)).epsilon(1e-14));
  for (double r : {20.0 * h, 80.0 * h}) {
    const double far = love_square_displacement(r, 0.0, h, kEStar);
    const double point = h * h / (std::numbers::pi * kEStar * r);
    CHECK(std::abs(far / point - 1.0) < 0.2 * (h / r) * (h / r));  // quadrupole error ~ (h/r)²/8
  }
}

TEST_CASE("spectral kernel: a sinusoidal pressure gives 2 p0 cos(qx)/(E* q) to round-off") {
  for (const auto& k : {std::pair{1L, 0L}, std::pair{3L, 0L}, std::pair{2L, 5L}, std::pair{16L, 0L}}) {
    CAPTURE(k.first);
    CAPTURE(k.second);
    CHECK(sinusoid_error(32, k.first, k.second, HalfSpaceKernel::kSpectralPoint) < 1e-12);
  }
}

TEST_CASE("element kernel: sinusoid error is O((qh)^2) and converges at second order") {
  double previous = 0.0;
  for (std::size_t n : {16, 32, 64, 128}) {
    const double e = sinusoid_error(n, 2, 1, HalfSpaceKernel::kLoveElement);
    const double qh = 2.0 * std::numbers::pi * std::sqrt(5.0) / static_cast<double>(n);
    CAPTURE(n);
    CAPTURE(e);
    CHECK(e < 0.1 * qh * qh);  // (qh)²/24-type flattening of the cosine by the elements
    MESSAGE("sinusoid (2,1) element kernel n=" << n << " error/amplitude=" << e);
    if (previous > 0.0) CHECK(previous / e > 3.0);                            // second order ...
    if (n == 128) CHECK(previous / e == doctest::Approx(4.0).epsilon(0.05));  // ... asymptotically
    previous = e;
  }
}

TEST_CASE("element kernel reproduces Love's influence coefficients of one loaded element") {
  // One element at pressure 1 in a 64 × 64 cell: differences u_0 − u_j equal Love(0) − Love(x_j) up to
  // the periodic images (second order in offset/l, < 1e-4 here) and the alias-sum truncation.
  const std::size_t n = 64;
  const double h = 1e-4, l = h * static_cast<double>(n);
  const HalfSpace hs = make(l, n, HalfSpaceKernel::kLoveElement);
  std::vector<double> p(n * n, 0.0), u(n * n);
  p[0] = 1.0;
  hs.displacement(p, u);
  const double self = love_square_displacement(0.0, 0.0, h, kEStar);
  for (const auto& o : {std::pair{1UL, 0UL}, std::pair{1UL, 1UL}, std::pair{3UL, 2UL}, std::pair{0UL, 4UL}}) {
    const double x = static_cast<double>(o.first) * h, y = static_cast<double>(o.second) * h;
    const double want = self - love_square_displacement(x, y, h, kEStar);
    const double got = u[0] - u[o.second * n + o.first];
    CAPTURE(o.first);
    CAPTURE(o.second);
    CHECK(std::abs(got - want) < 1e-4 * self);
  }
  double mean = 0.0;
  for (double v : u) mean += v;
  CHECK(std::abs(mean) / static_cast<double>(n * n) < 1e-12 * self);  // the q = 0 mode is the caller's
}

TEST_CASE("uniform pressure on a disc: centre minus edge = 2 p0 a (1 - 2/pi)/E* within 1 %") {
  for (HalfSpaceKernel kernel : {HalfSpaceKernel::kLoveElement, HalfSpaceKernel::kSpectralPoint}) {
    double previous = 1.0;
    for (std::size_t n : {64, 128, 256}) {
      const DiscResult d = disc(n, kernel);
      const double rel = std::abs(d.computed / d.exact - 1.0);
      CAPTURE(n);
      CAPTURE(rel);
      MESSAGE("disc kernel " << static_cast<int>(kernel) << " n=" << n << " a/h=" << n / 16
                             << " rel error=" << rel);
      if (n >= 128) CHECK(rel < 0.01);
      CHECK(rel < previous);  // converges with the grid
      previous = rel;
    }
  }
}
