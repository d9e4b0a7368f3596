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

TEST_CASE("kernel::integrate_two: two particles per lane, bit for bit two integrate_one calls") {
  // 2 x 48 particles with the damping classes of the test above in their forces and velocities, some fixed
  // or driven (those pairs take the scalar path), damped and undamped; every array and both drifts compared.
  const double inf = std::numeric_limits<double>::infinity();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<double> vals = {1.0, -1.0, 3.5e-3, -7e10, 1e-300, -tiny,
                                    0.0, -0.0, inf,    -inf,  2.5,    -4e-7};
  constexpr std::size_t kN = 48;
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 2.0);
  struct State {
    std::vector<double> a[30];
    std::vector<std::uint8_t> flags;
    std::vector<std::int32_t> driver;
    kernel::ParticlePtrs ptrs() {
      auto d = [&](int k) { return a[k].data(); };
      return {d(0),  d(1),  d(2),  d(3),  d(4),  d(5),  d(6),  d(7),  d(8),         d(9),
              d(10), d(11), d(12), d(13), d(14), d(15), d(16), d(17), d(18),        d(19),
              d(20), d(21), d(22), d(23), d(24), d(25), d(26), d(27), flags.data(), driver.data()};
    }
  };
  State s0;
  for (auto& v : s0.a) v.resize(kN);
  s0.flags.assign(kN, kFlagNone);
  s0.driver.assign(kN, -1);
  std::vector<Acc> ac(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    for (int k = 0; k < 30; ++k) s0.a[k][i] = u(rng);
    for (int k = 22; k < 25; ++k) s0.a[k][i] = pos(rng) * (k == 24 ? 1.0 : 1e-6);  // mass, inertia, scale
    for (int k = 0; k < 3; ++k) {
      s0.a[3 + k][i] = vals[(i + 3 * static_cast<std::size_t>(k)) % vals.size()];      // v
      s0.a[6 + k][i] = vals[(i + 5 + 7 * static_cast<std::size_t>(k)) % vals.size()];  // w
      ac[i].f[k] = vals[(i / 2 + 11 * static_cast<std::size_t>(k)) % vals.size()] * 1e-3;
      ac[i].t[k] = vals[(i / 3 + 5 * static_cast<std::size_t>(k)) % vals.size()] * 1e-9;
    }
    if (i % 13 == 5) s0.flags[i] = kFlagFixed;
    if (i % 17 == 8) s0.flags[i] = kFlagTracked;  // no effect on dynamics: the lane path
    if (i % 19 == 10) {
      s0.flags[i] = kFlagDriven;
      s0.driver[i] = 0;
    }
  }
  Wall walls[1];
  walls[0].velocity = {1e-3, -2e-3, 3e-3};
  std::size_t exact = 0, nan = 0;
  for (const double alpha : {0.7, 0.0}) {
    State one = s0, two = s0;
    const double dt = 3.7e-7;
    double d1[kN], d2[kN];
    for (std::size_t i = 0; i < kN; ++i)
      d1[i] = kernel::integrate_one(one.ptrs(), ac.data(), walls, dt, alpha, alpha != 0.0, i);
    for (std::size_t i = 0; i < kN; i += 2) {
      kernel::integrate_two(two.ptrs(), ac.data(), walls, dt, alpha, alpha != 0.0, i, d2[i], d2[i + 1]);
    }
    for (std::size_t i = 0; i < kN; ++i) {
      CAPTURE(i);
      CAPTURE(alpha);
      const auto same = [&](double a, double b) {
        // A NaN (inf - inf of the test classes) stays a NaN; its sign bit is not fixed (see above).
        if (std::isnan(a)) {
          CHECK(std::isnan(b));
          ++nan;
        } else {
          CHECK(same_bits(a, b));
          ++exact;
        }
      };
      same(d1[i], d2[i]);
      for (int k = 0; k < 30; ++k) same(one.a[k][i], two.a[k][i]);
    }
  }
  CHECK(exact > 20 * nan);
}

TEST_CASE("kernel::reset_history: cleared exactly when a component compares unequal to zero") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<double> vals = {0.0, -0.0, tiny, -tiny, 1e-300, -2.5, inf, -inf, nan, -nan};
  std::size_t cleared = 0, kept = 0;
  for (const double x : vals) {
    for (const double y : vals) {
      for (const double z : vals) {
        PairSlot s;
        s.h = {x, y, z};
        kernel::reset_history(s);
        const bool set = x != 0.0 || y != 0.0 || z != 0.0;  // the scalar test it replaces
        const double wx = set ? 0.0 : x, wy = set ? 0.0 : y, wz = set ? 0.0 : z;
        CHECK(same_bits(s.h.x, wx));  // a kept -0.0 stays -0.0, a cleared one is +0.0
        CHECK(same_bits(s.h.y, wy));
        CHECK(same_bits(s.h.z, wz));
        ++(set ? cleared : kept);
      }
    }
  }
  CHECK(kept == 8);  // the eight combinations of +0 and -0
  CHECK(cleared == 1000 - 8);
}

TEST_CASE("kernel::pack_two: two particles' records bit for bit those of two pack_one calls") {
  constexpr std::size_t kN = 10;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> a[30];
  for (auto& v : a) {
    v.resize(kN);
    for (auto& x : v) x = u(rng);
  }
  a[15][3] = -0.0;  // ext_fx: -0 + m g_x with g_x = 0 is +0
  std::vector<std::uint8_t> flags(kN, kFlagNone);
  std::vector<std::int32_t> driver(kN, -1);
  auto d = [&](int k) { return a[k].data(); };
  const kernel::ParticlePtrs P{d(0),  d(1),  d(2),  d(3),  d(4),         d(5),         d(6),  d(7),
                               d(8),  d(9),  d(10), d(11), d(12),        d(13),        d(14), d(15),
                               d(16), d(17), d(18), d(19), d(20),        d(21),        d(22), d(23),
                               d(24), d(25), d(26), d(27), flags.data(), driver.data()};
  for (const Vec3 g : {Vec3{0.0, 0.0, -9.81}, Vec3{1.5, -2.5, 0.0}}) {
    std::vector<KinRec> k1(kN), k2(kN);
    std::vector<Acc> c1(kN), c2(kN);
    std::memset(static_cast<void*>(k2.data()), 0xff, kN * sizeof(KinRec));  // the pads must be written
    for (std::size_t i = 0; i < kN; ++i) kernel::pack_one(P, k1.data(), c1.data(), g, i);
    for (std::size_t i = 0; i < kN; i += 2) kernel::pack_two(P, k2.data(), c2.data(), g, i);
    CHECK(std::memcmp(k1.data(), k2.data(), kN * sizeof(KinRec)) == 0);
    CHECK(std::memcmp(c1.data(), c2.data(), kN * sizeof(Acc)) == 0);
    CHECK(same_bits(k1[4].vx, a[3][4]));  // the fields are where the pair loops read them
    CHECK(same_bits(k1[4].r, a[21][4]));
    CHECK(same_bits(c1[5].f[1], a[16][5] + a[22][5] * g.y));
    CHECK(same_bits(c1[5].t[2], a[20][5]));
  }
}
