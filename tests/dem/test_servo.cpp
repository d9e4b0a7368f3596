// Stress-servo wall on an elastic pack: converges to the target stress within 0.5 %, and the platen
// settlement matches the closed-form compliance of the pack.
#include <doctest/doctest.h>

#include <cmath>

#include "dem/dem_fixtures.hpp"
#include "dem_engine/world.hpp"

using namespace chanfrac::dem;
using chanfrac::dem::test::free_settings;
using chanfrac::dem::test::simple_material;

namespace {

struct Column {
  World world;
  std::size_t top = 0, bottom = 0;
  double area = 0.0;
  double compliance = 0.0;  ///< per column [m/N]
  std::size_t columns = 0;
};

/// Simple cubic lattice (nxy × nxy × nz touching spheres) in a box periodic in x and y, on a fixed bottom
/// wall, with a stress-servo top wall. Every vertical column is a chain of springs in series: two wall
/// contacts k_w = k_particle (rigid wall) and nz − 1 sphere contacts k_c = k_particle/2, so the settlement
/// of the top wall under a column force F is F (2/k_w + (nz − 1)/k_c) (lateral contacts carry nothing).
Column make_column(double target, int threads) {
  const Material m = simple_material(0.5);
  const double r = 1e-3;
  const int nxy = 4, nz = 5;
  const double side = 2.0 * r * nxy;
  WorldSettings s = free_settings(0.0);
  s.local_damping = 0.7;
  s.threads = threads;
  s.box = Box{{0.0, 0.0, 0.0}, {side, side, 1.0}, {true, true, false}};
  Column c{World(s, {m})};
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < nxy; ++j) {
      for (int i = 0; i < nxy; ++i) {
        c.world.add_particle({r * (1 + 2 * i), r * (1 + 2 * j), r * (1 + 2 * k)}, r, 0);
      }
    }
  }
  Wall bottom;
  bottom.point = {0.0, 0.0, 0.0};
  bottom.normal = {0.0, 0.0, 1.0};
  c.bottom = c.world.add_wall(bottom);
  Wall top;
  top.point = {0.0, 0.0, 2.0 * r * nz};
  top.normal = {0.0, 0.0, -1.0};
  top.servo.enabled = true;
  top.servo.target_stress = target;
  top.servo.area = side * side;
  top.servo.relaxation = 0.5;
  top.servo.max_speed = 0.02;
  c.top = c.world.add_wall(top);
  c.area = side * side;
  c.columns = static_cast<std::size_t>(nxy * nxy);
  const double kp = particle_normal_stiffness(m, r);
  c.compliance = 2.0 / kp + static_cast<double>(nz - 1) / series_stiffness(kp, kp);
  c.world.set_timestep(0.2 * c.world.critical_timestep());
  return c;
}

/// Steps in blocks until the servo's stress is within tol of the target for a whole block.
std::size_t settle(Column& c, double tol, std::size_t max_steps) {
  std::size_t done = 0;
  int good = 0;
  while (done < max_steps && good < 3) {
    bool ok = true;
    for (int k = 0; k < 200; ++k) {
      c.world.step();
      const double err = c.world.wall_state(c.top).stress / c.world.wall(c.top).servo.target_stress - 1.0;
      ok = ok && std::abs(err) < tol;
    }
    done += 200;
    good = ok ? good + 1 : 0;
  }
  return done;
}

}  // namespace

TEST_CASE("servo wall on an elastic lattice converges to the target stress within 0.5 % and stays there") {
  const double sigma1 = 1e5;  // Pa
  Column c = make_column(sigma1, 1);
  const std::size_t steps = settle(c, 1e-3, 200000);
  REQUIRE(steps < 200000);
  const WallState& top = c.world.wall_state(c.top);
  CHECK(top.stress == doctest::Approx(sigma1).epsilon(0.005));
  // Equilibrium: the bottom wall carries the same force.
  const double bottom_stress = dot(c.world.wall_state(c.bottom).force, Vec3{0.0, 0.0, -1.0}) / c.area;
  CHECK(bottom_stress == doctest::Approx(sigma1).epsilon(0.005));
  CHECK(c.world.unbalanced_force_ratio() < 1e-3);
  // Settlement of the platen against the series compliance of the columns.
  const double f_col = sigma1 * c.area / static_cast<double>(c.columns);
  CHECK(-top.displacement.z == doctest::Approx(f_col * c.compliance).epsilon(0.01));

  // Second stage: doubled target. The settlement must double (linear springs).
  c.world.wall(c.top).servo.target_stress = 2.0 * sigma1;
  REQUIRE(settle(c, 1e-3, 200000) < 200000);
  CHECK(c.world.wall_state(c.top).stress == doctest::Approx(2.0 * sigma1).epsilon(0.005));
  CHECK(-c.world.wall_state(c.top).displacement.z ==
        doctest::Approx(2.0 * f_col * c.compliance).epsilon(0.01));
}

TEST_CASE("servo on the lattice: one and two threads give the same wall trajectory bit for bit") {
  Column a = make_column(1e5, 1);
  Column b = make_column(1e5, 2);
  a.world.step(1500);
  b.world.step(1500);
  CHECK(a.world.wall(a.top).point == b.world.wall(b.top).point);
  CHECK(a.world.wall_state(a.top).stress == b.world.wall_state(b.top).stress);
}
