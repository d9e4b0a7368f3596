// The laws written once for a double or a vector of doubles (lanes.hpp): the per-lane selects keep the
// scalar law's special cases, and (in an AVX build, where the pair loop runs four pairs at once) a pair in
// a lane gets bitwise the scalar kernel's force and history, touching or not, across a periodic image or not.
#include <doctest/doctest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/integrate.hpp"
#include "dem_engine/pair_geometry.hpp"
#include "dem_engine/pair_kernels.hpp"

using namespace chanfrac::dem;

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

PairGeom geom_along_z() {
  PairGeom g{};
  g.nz = 1.0;
  g.overlap = 1e-5;
  g.da = g.db = 5e-4;
  return g;
}

}  // namespace

TEST_CASE("rotate_into_plane keeps a zero history and drops a history along the normal") {
  const PairGeom g = geom_along_z();
  double hx = 0.0, hy = -0.0, hz = 0.0;
  rotate_into_plane(hx, hy, hz, g, 0.3);
  CHECK(same_bits(hx, 0.0));
  CHECK(same_bits(hy, -0.0));  // untouched, sign of zero included
  CHECK(same_bits(hz, 0.0));
  // h ∥ n: the projection is zero (p2 = 0), nothing to rescale, h becomes 0 (no NaN from |h|/|p|).
  hx = 0.0, hy = 0.0, hz = 2.5;
  rotate_into_plane(hx, hy, hz, g, 0.3);
  CHECK(hx == 0.0);
  CHECK(hy == 0.0);
  CHECK(hz == 0.0);
  // Tilted h, no spin: the in-plane part is rescaled to |h| (|(3, 0, 4)| = 5 → (5, 0, 0)).
  hx = 3.0, hy = 0.0, hz = 4.0;
  rotate_into_plane(hx, hy, hz, g, 0.0);
  CHECK(hx == doctest::Approx(5.0).epsilon(1e-15));
  CHECK(hy == 0.0);
  CHECK(hz == 0.0);
}

TEST_CASE("coulomb_cap leaves a sticking force alone and scales a sliding one to mu F_n") {
  double fx = 3.0, fy = 4.0, fz = 0.0;
  CHECK_FALSE(coulomb_cap(fx, fy, fz, 5.0));  // |F| = μF_n: not above the limit
  CHECK(fx == 3.0);
  CHECK(fy == 4.0);
  CHECK(coulomb_cap(fx, fy, fz, 2.5));
  CHECK(fx == doctest::Approx(1.5));
  CHECK(fy == doctest::Approx(2.0));
  CHECK(fz == 0.0);
  fx = 1.0, fy = 0.0, fz = 0.0;
  CHECK(coulomb_cap(fx, fy, fz, 0.0));  // no normal force: no shear force
  CHECK(fx == 0.0);
}

#if defined(__AVX__)
TEST_CASE("four pairs in lanes give bitwise the scalar kernel's forces and histories") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<KinRec> kin(40);
  for (auto& k : kin) {
    k = {5e-3 * u(rng), 5e-3 * u(rng), 5e-3 * u(rng), 5e-4 * (1.2 + 0.2 * u(rng)),
         0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng), 0.0,
         20.0 * u(rng), 20.0 * u(rng), 20.0 * u(rng), 0.0};
  }
  std::array<Vec3, 27> shift{};
  shift[14] = {1e-3, 0.0, 0.0};
  std::size_t touching = 0, apart = 0;
  for (int trial = 0; trial < 200; ++trial) {
    PairSlot s[lanes::kLanes];
    for (auto& q : s) {
      q.i = static_cast<std::uint32_t>(rng() % 20);
      q.j = q.i + 1 + static_cast<std::uint32_t>(rng() % 19);
      // Place j next to i, overlapping or just apart, sometimes across an image.
      q.code = rng() % 3 == 0 ? 14 : 13;
      const Vec3 d{u(rng), u(rng), u(rng)};
      const double gap = (kin[q.i].r + kin[q.j].r) * (1.0 + 0.02 * u(rng)) / norm(d);
      kin[q.j].x = kin[q.i].x + gap * d.x - shift[q.code].x;
      kin[q.j].y = kin[q.i].y + gap * d.y;
      kin[q.j].z = kin[q.i].z + gap * d.z;
      q.c = {1e5 * (1.0 + 0.5 * u(rng)), 3e4, 0.5, 1e-2 * (1.0 + u(rng)), 5e-3};
      q.h = trial % 5 == 0 ? Vec3{} : Vec3{1e-3 * u(rng), 1e-3 * u(rng), 1e-3 * u(rng)};
    }
    PairSlot scalar[lanes::kLanes];
    std::memcpy(scalar, s, sizeof s);
    PairForce lane_out[lanes::kLanes];
    const unsigned bits = kernel::contact_lanes(kin.data(), shift.data(), s, lane_out, 7.5e-7);
    for (int l = 0; l < lanes::kLanes; ++l) {
      CAPTURE(trial);
      CAPTURE(l);
      PairForce ref;
      const bool touch = kernel::contact_kernel<false>(kin.data(), shift.data(), scalar[l], ref, 7.5e-7);
      REQUIRE(touch == (((bits >> l) & 1U) != 0));
      (touch ? touching : apart)++;
      CHECK(same_bits(s[l].h.x, scalar[l].h.x));
      CHECK(same_bits(s[l].h.y, scalar[l].h.y));
      CHECK(same_bits(s[l].h.z, scalar[l].h.z));
      if (!touch) continue;
      const double a[9] = {lane_out[l].f.x,  lane_out[l].f.y,  lane_out[l].f.z,
                           lane_out[l].ti.x, lane_out[l].ti.y, lane_out[l].ti.z,
                           lane_out[l].tj.x, lane_out[l].tj.y, lane_out[l].tj.z};
      const double b[9] = {ref.f.x,  ref.f.y,  ref.f.z,  ref.ti.x, ref.ti.y,
                           ref.ti.z, ref.tj.x, ref.tj.y, ref.tj.z};
      for (int c = 0; c < 9; ++c) CHECK(same_bits(a[c], b[c]));
    }
  }
  CHECK(touching > 100);
  CHECK(apart > 100);
}
#endif

TEST_CASE("kernel::sgn: +1, -1 and +0 as the int difference gave them, bit for bit (local damping)") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (const double v : {1.0, -1.0, 3.5, -7e10, 1e-300, -1e-300, tiny, -tiny, inf, -inf}) {
    CHECK(same_bits(kernel::sgn(v), v > 0.0 ? 1.0 : -1.0));
  }
  for (const double v : {0.0, -0.0, nan, -nan}) CHECK(same_bits(kernel::sgn(v), 0.0));  // +0.0, not -0.0
}

TEST_CASE("kernel::damp_all: the six damped components two at a time, bit for bit the scalar update") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<double> vals = {1.0, -1.0, 3.5e-3, -7e10, 1e-300, -tiny, 0.0, -0.0, inf, -inf, nan, 2.5};
  const double im = 1.25e-3, ii = 7.5e4;  // distinct: a component damped with the other's factor shows
  std::size_t checked = 0, exact = 0;
  for (const double alpha : {0.7, 0.0, 1.0}) {
    for (std::size_t s = 0; s < vals.size() * vals.size(); ++s) {
      // Each component gets its own (v, f) from the classes above, shifted per component.
      double v[6], f[6], want[6];
      for (int k = 0; k < 6; ++k) {
        v[k] = vals[(s + 5 * static_cast<std::size_t>(k)) % vals.size()];
        f[k] = vals[(s / vals.size() + 7 * static_cast<std::size_t>(k)) % vals.size()];
        want[k] = v[k] + (f[k] - alpha * std::abs(f[k]) * kernel::sgn(v[k])) * (k < 3 ? im : ii);
      }
      kernel::damp_all(v, f, alpha, im, ii);
      for (int k = 0; k < 6; ++k) {
        CAPTURE(k);
        // A NaN stays a NaN; its sign bit is left open by IEEE 754 and depends on the operand order the
        // compiler picks for a commutative operation (the scalar formula compiled twice can differ there).
        if (std::isnan(want[k])) {
          CHECK(std::isnan(v[k]));
        } else {
          CHECK(same_bits(v[k], want[k]));
          ++exact;
        }
        ++checked;
      }
    }
  }
  CHECK(checked == 3 * 144 * 6);
  CHECK(exact > checked / 2);  // most results are numbers, compared bit for bit
}
