// Linear contact law against closed forms: impact duration and energy, shear spring and Coulomb cap,
// conservation laws, periodic images, thread-count independence.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include "dem/dem_fixtures.hpp"
#include "dem_engine/contact_law.hpp"
#include "dem_engine/world.hpp"

using namespace chanfrac::dem;
using chanfrac::dem::test::free_settings;
using chanfrac::dem::test::simple_material;

TEST_CASE("series stiffness and friction combination (PFC 4 convention)") {
  CHECK(series_stiffness(2.0, 2.0) == doctest::Approx(1.0));
  CHECK(series_stiffness(3.0, 6.0) == doctest::Approx(2.0));
  CHECK(series_stiffness(5.0, std::numeric_limits<double>::infinity()) == 5.0);
  Material a = simple_material(0.3), b = simple_material(0.9);
  const ContactParams c = make_contact_params(a, 1e-3, b, 0.5e-3);
  const double ka = 2.0 * 2e-3 * 1e8, kb = 2.0 * 1e-3 * 1e8;
  CHECK(c.kn == doctest::Approx(ka * kb / (ka + kb)));
  CHECK(c.friction == 0.3);
}

TEST_CASE("normal impact: contact lasts pi sqrt(m*/k) and conserves energy without damping") {
  const double r = 1e-3, v0 = 0.05;
  const Material m = simple_material();
  const double mass = sphere_mass(m.density, r);
  const double k = make_contact_params(m, r, m, r).kn;
  const double mstar = 0.5 * mass;
  const double t_expected = std::numbers::pi * std::sqrt(mstar / k);
  World w(free_settings(t_expected / 2000.0), {m});
  const auto a = w.add_particle({0.0, 0.0, 0.0}, r, 0);
  const auto b = w.add_particle({2.0 * r + 1e-6, 0.0, 0.0}, r, 0);
  w.particles().set_velocity(a, {v0, 0.0, 0.0});
  w.particles().set_velocity(b, {-v0, 0.0, 0.0});
  const double e0 = w.kinetic_energy();
  std::size_t in_contact = 0;
  bool started = false, ended = false;
  for (int s = 0; s < 20000 && !ended; ++s) {
    w.step();
    const bool touching = w.contact_count() == 1;
    if (touching) {
      started = true;
      ++in_contact;
    } else if (started) {
      ended = true;
    }
  }
  REQUIRE(ended);
  const double duration = static_cast<double>(in_contact) * w.settings().timestep;
  CHECK(duration == doctest::Approx(t_expected).epsilon(0.01));
  CHECK(w.kinetic_energy() == doctest::Approx(e0).epsilon(1e-3));
  CHECK(w.particles().vx[b] == doctest::Approx(v0).epsilon(1e-3));
}

TEST_CASE("normal dashpot: LAMMPS gran/hooke restitution exp(-gamma_n t_c / 2)") {
  // For F_n = k δ − m* γ_n v_n the damped oscillator gives e = exp(−γ_n π / (2 ω_d)), ω_d² = k/m* − γ_n²/4.
  const double r = 1e-3, v0 = 0.05;
  const Material m = simple_material();
  const double mass = sphere_mass(m.density, r);
  const double k = make_contact_params(m, r, m, r).kn;
  const double mstar = 0.5 * mass;
  const double gamma_n = 0.4 * std::sqrt(k / mstar);
  const double wd = std::sqrt(k / mstar - 0.25 * gamma_n * gamma_n);
  WorldSettings s = free_settings(std::numbers::pi / wd / 4000.0);
  s.damping.gamma_n = gamma_n;
  World w(s, {m});
  const auto a = w.add_particle({0.0, 0.0, 0.0}, r, 0);
  const auto b = w.add_particle({2.0 * r + 1e-7, 0.0, 0.0}, r, 0);
  w.particles().set_velocity(a, {v0, 0.0, 0.0});
  w.particles().set_velocity(b, {-v0, 0.0, 0.0});
  w.step(12000);
  // The no-tension clamp ends the contact slightly before the damped half period; the exact e for
  // the clamped law is not this closed form, so allow 3 %.
  const double e = w.particles().vx[b] / v0;
  CHECK(e == doctest::Approx(std::exp(-gamma_n * std::numbers::pi / (2.0 * wd))).epsilon(0.03));
}

TEST_CASE("tangential loading: shear force grows at k_s per unit slip and saturates at mu F_n") {
  // Both particles fixed (not integrated) with a prescribed tangential velocity of B: pure kinematic slip.
  const double r = 1e-3, overlap = 1e-6, mu = 0.4, vt = 1e-3, dt = 1e-6;
  const Material m = simple_material(mu);
  const ContactParams c = make_contact_params(m, r, m, r);
  World w(free_settings(dt), {m});
  w.add_particle({0.0, 0.0, 0.0}, r, 0, kFlagFixed);
  const auto b = w.add_particle({2.0 * r - overlap, 0.0, 0.0}, r, 0, kFlagFixed);
  w.particles().set_velocity(b, {0.0, vt, 0.0});
  const double fn = c.kn * overlap;
  const double slip_at_cap = mu * fn / c.ks;
  const auto steps_to_cap = static_cast<std::size_t>(slip_at_cap / (vt * dt));
  for (std::size_t s = 1; s <= 2 * steps_to_cap; ++s) {
    w.step();
    Vec3 f{};
    w.for_each_contact([&](const ContactInfo& ci) { f = ci.force; });
    CHECK(f.x == doctest::Approx(fn).epsilon(1e-12));
    const double slip = static_cast<double>(s) * vt * dt;
    const double expected = std::min(c.ks * slip, mu * fn);
    CHECK(-f.y == doctest::Approx(expected).epsilon(1e-9));
  }
  // Reversal after sliding: the spring unloads at k_s from the cap.
  w.particles().set_velocity(b, {0.0, -vt, 0.0});
  w.step();
  Vec3 f{};
  w.for_each_contact([&](const ContactInfo& ci) { f = ci.force; });
  CHECK(-f.y == doctest::Approx(mu * fn - c.ks * vt * dt).epsilon(1e-9));
}

TEST_CASE("shear spring rotates with the contact plane: rigid rotation of a loaded pair keeps |F_s|") {
  const double a = 0.01;
  PairGeom g{};
  g.nx = std::cos(a);
  g.ny = std::sin(a);
  double hx = 0.0, hy = 2.0, hz = 0.0;
  rotate_into_plane(hx, hy, hz, g, 0.0);
  CHECK(hx * g.nx + hy * g.ny + hz * g.nz == doctest::Approx(0.0).scale(1.0));
  CHECK(std::sqrt(hx * hx + hy * hy + hz * hz) == doctest::Approx(2.0));
  PairGeom gx{};
  gx.nx = 1.0;
  double sx = 0.0, sy = 1.0, sz = 0.0;
  rotate_into_plane(sx, sy, sz, gx, 1e-3);
  CHECK(sz == doctest::Approx(1e-3));
}

namespace {

World random_cluster(int threads, bool bonded, double damping, int blocks = 4) {
  Material m = simple_material(0.5, 5e5);
  WorldSettings s = free_settings(0.0);
  s.local_damping = damping;
  s.threads = threads;
  s.parallel_blocks = blocks;
  World w(s, {m});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r = 1e-3;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      for (int k = 0; k < 5; ++k) {
        const Vec3 x{(2.0 * i + 0.1 * u(rng)) * r * 0.98, (2.0 * j + 0.1 * u(rng)) * r * 0.98,
                     (2.0 * k + 0.1 * u(rng)) * r * 0.98};
        const auto p = w.add_particle(x, r * (1.0 + 0.05 * u(rng)), 0);
        w.particles().set_velocity(p, {0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)});
        w.particles().set_spin(p, {20.0 * u(rng), 20.0 * u(rng), 20.0 * u(rng)});
      }
    }
  }
  if (bonded) w.bond_neighbours(0.05 * r, [](std::size_t a, std::size_t b) { return (a + b) % 3 != 0; });
  w.set_timestep(0.2 * w.critical_timestep());
  return w;
}

}  // namespace

TEST_CASE("isolated cluster: total force ~ 0, momentum and angular momentum conserved without damping") {
  World w = random_cluster(1, true, 0.0);
  const Vec3 p0 = w.linear_momentum();
  const Vec3 l0 = w.angular_momentum();
  double lscale = 0.0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    lscale += w.particles().inertia[i] * norm(w.particles().spin(i));
  }
  double max_fsum = 0.0, max_fabs = 0.0;
  for (int s = 0; s < 400; ++s) {
    w.step(5);
    Vec3 fsum{};
    double fabs = 0.0;
    for (std::size_t i = 0; i < w.particles().size(); ++i) {
      fsum += w.particles().force(i);
      fabs += norm(w.particles().force(i));
    }
    max_fsum = std::max(max_fsum, norm(fsum));
    max_fabs = std::max(max_fabs, fabs);
  }
  REQUIRE(max_fabs > 0.0);
  CHECK(max_fsum < 1e-12 * max_fabs);
  const double pscale = 0.02 * w.particles().mass[0] * static_cast<double>(w.particles().size());
  CHECK(norm(w.linear_momentum() - p0) < 1e-12 * pscale);
  CHECK(norm(w.angular_momentum() - l0) < 1e-10 * lscale);
  CHECK(w.tensile_failure_count() + w.shear_failure_count() > 0);  // bonds broke, laws still conservative
}

TEST_CASE("one and two threads give bitwise identical trajectories") {
  World a = random_cluster(1, true, 0.7);
  World b = random_cluster(2, true, 0.7);
  Wall floor;
  floor.point = {0.0, 0.0, -1.2e-3};
  floor.normal = {0.0, 0.0, 1.0};
  a.add_wall(floor);
  b.add_wall(floor);
  a.set_gravity({0.0, 0.0, -9.81});
  b.set_gravity({0.0, 0.0, -9.81});
  a.step(1500);
  b.step(1500);
  const auto& pa = a.particles();
  const auto& pb = b.particles();
  REQUIRE(pa.size() == pb.size());
  CHECK(std::memcmp(pa.x.data(), pb.x.data(), pa.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(pa.wz.data(), pb.wz.data(), pa.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(pa.fz.data(), pb.fz.data(), pa.size() * sizeof(double)) == 0);
  CHECK(a.bond_failures().size() == b.bond_failures().size());
  CHECK(a.wall_state(0).force == b.wall_state(0).force);
}

TEST_CASE("bitwise identical for 1, 2 and 3 threads whatever the block count, with a loose bond and a wall") {
  for (const int blocks : {1, 4, 7}) {
    CAPTURE(blocks);
    std::vector<World> worlds;
    for (const int threads : {1, 2, 3}) {
      worlds.push_back(random_cluster(threads, true, 0.7, blocks));
      World& w = worlds.back();
      // Opposite corners of the cluster, ~8 mm apart: no neighbour slot, so the bond runs in the loose loop.
      w.add_bond(0, w.particles().size() - 1);
      Wall floor;
      floor.point = {0.0, 0.0, -1.2e-3};
      floor.normal = {0.0, 0.0, 1.0};
      w.add_wall(floor);
      w.set_gravity({0.0, 0.0, -9.81});
      w.step(800);
    }
    const auto& p1 = worlds[0].particles();
    for (std::size_t t = 1; t < worlds.size(); ++t) {
      CAPTURE(t + 1);
      const auto& pt = worlds[t].particles();
      REQUIRE(p1.size() == pt.size());
      CHECK(std::memcmp(p1.x.data(), pt.x.data(), p1.size() * sizeof(double)) == 0);
      CHECK(std::memcmp(p1.vy.data(), pt.vy.data(), p1.size() * sizeof(double)) == 0);
      CHECK(std::memcmp(p1.wz.data(), pt.wz.data(), p1.size() * sizeof(double)) == 0);
      CHECK(std::memcmp(p1.tx.data(), pt.tx.data(), p1.size() * sizeof(double)) == 0);
      CHECK(worlds[0].bond_failures().size() == worlds[t].bond_failures().size());
      CHECK(worlds[0].wall_state(0).force == worlds[t].wall_state(0).force);
      const auto& b1 = worlds[0].bonds();
      const auto& bt = worlds[t].bonds();
      CHECK(std::memcmp(b1.bendx.data(), bt.bendx.data(), b1.size() * sizeof(double)) == 0);
    }
    // The loose bond did act (it carries a normal force).
    CHECK(worlds[0].bonds().fn.back() != 0.0);
  }
}

TEST_CASE("a particle that flew off (blown-up system) stops the run with a message naming it") {
  World w(free_settings(0.0), {simple_material(0.5)});
  w.add_particle({0.0, 0.0, 0.0}, 1e-3, 0);
  w.add_particle({0.0, 0.0, 3e5}, 1e-3, 0);  // 300 km away: 1e8 neighbour cells along z
  w.set_timestep(1e-7);
  CHECK_THROWS_WITH_AS(w.step(), doctest::Contains("particle 1 is at"), std::runtime_error);
}

TEST_CASE("parallel_blocks outside [1, 4096] is refused with its name and range") {
  WorldSettings s = free_settings(0.0);
  s.parallel_blocks = 0;
  CHECK_THROWS_WITH_AS(World(s, {simple_material(0.5)}),
                       doctest::Contains("parallel_blocks = 0 must be in [1, 4096]"), std::invalid_argument);
}

TEST_CASE("periodic boundary: a pair straddling the boundary behaves exactly as in the middle") {
  const double r = 1e-3, len = 10e-3;
  const Material m = simple_material(0.5);
  const auto make = [&](double x_a) {
    WorldSettings s = free_settings(0.0);
    s.box = Box{{0.0, 0.0, 0.0}, {len, len, len}, {true, true, true}};
    World w(s, {m});
    const auto a = w.add_particle({x_a, 5e-3, 5e-3}, r, 0);
    const auto b = w.add_particle({x_a + 2.0 * r - 2e-5, 5.3e-3, 5.1e-3}, r, 0);
    w.particles().set_velocity(a, {0.01, 0.004, 0.0});
    w.particles().set_velocity(b, {-0.01, -0.002, 0.003});
    w.particles().set_spin(a, {3.0, -1.0, 2.0});
    w.set_timestep(0.05 * w.critical_timestep());
    return w;
  };
  World mid = make(4e-3);
  World edge = make(len - 1.1e-3);  // B starts beyond hi and is wrapped to the other side
  for (int s = 0; s < 3000; ++s) {
    mid.step();
    edge.step();
  }
  // Same dynamics up to rounding (coordinates of different magnitude round differently).
  const Vec3 d_mid = mid.separation(0, 1), d_edge = edge.separation(0, 1);
  CHECK(norm(d_mid - d_edge) < 1e-10 * norm(d_mid));
  CHECK(norm(mid.particles().velocity(1) - edge.particles().velocity(1)) <
        1e-9 * norm(mid.particles().velocity(1)));
  CHECK(norm(mid.particles().spin(0) - edge.particles().spin(0)) < 1e-7 * norm(mid.particles().spin(0)));
  CHECK(norm(mid.particles().spin(0) - Vec3{3.0, -1.0, 2.0}) > 1e-3);  // the contact did act
  CHECK(norm(mid.displacement(1) - edge.displacement(1)) < 1e-12);
}

TEST_CASE("density scaling makes every particle's critical step the target; keep_larger never lowers it") {
  const double r = 1e-3;
  const Material m = simple_material();
  World w(free_settings(0.0), {m});
  const auto a = w.add_particle({0.0, 0.0, 0.0}, r, 0);
  const auto b = w.add_particle({2.0 * r - 1e-6, 0.0, 0.0}, r, 0);
  w.set_timestep(1e-9);
  const double dt0 = w.critical_timestep();
  const double target = 20.0 * dt0;
  const double f = w.apply_density_scaling(target);
  CHECK(f == doctest::Approx(400.0).epsilon(1e-9));  // (target / Δt_crit)²
  CHECK(w.critical_timestep() == doctest::Approx(target).epsilon(1e-9));

  // b leaves: without neighbours neither particle needs scaling ...
  w.particles().z[b] = 50.0 * r;
  w.invalidate_neighbours();
  CHECK(w.apply_density_scaling(target, true) == doctest::Approx(400.0).epsilon(1e-9));
  CHECK(w.particles().density_scale[a] == doctest::Approx(400.0).epsilon(1e-9));  // kept
  CHECK(w.apply_density_scaling(target) == 1.0);
  CHECK(w.particles().density_scale[a] == 1.0);  // recomputed from scratch
  CHECK(w.particles().density_scale[b] == 1.0);
}
