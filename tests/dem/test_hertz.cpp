// Hertz–Mindlin contact against closed forms (Johnson, Contact Mechanics §4, §7; Schwager & Pöschel 2008):
// force–overlap, impact duration, restitution with the LAMMPS gran/hertz/history dashpot, the Mindlin
// tangential stiffness and its Coulomb cap, the pair/wall rule and the material keys.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "dem/dem_fixtures.hpp"
#include "dem_engine/contact_law.hpp"
#include "dem_engine/material_file.hpp"
#include "dem_engine/world.hpp"

using namespace chanfrac::dem;
using chanfrac::dem::test::free_settings;
using chanfrac::dem::test::simple_material;

namespace {

Material hertz_material(double e = 70e9, double nu = 0.25, double friction = 0.5) {
  Material m = simple_material(friction);
  m.contact_model = ContactModel::kHertzMindlin;
  m.youngs_modulus = e;
  m.poisson_ratio = nu;
  return m;
}

/// Two equal spheres approaching head-on at ±v0/2 (relative speed v0); returns {duration, restitution}.
struct Impact {
  double duration = 0.0;
  double restitution = 0.0;
};
Impact head_on(const Material& m, double r, double v0, double gamma_n, double dt) {
  WorldSettings s = free_settings(dt);
  s.damping = {gamma_n, 0.0};
  World w(s, {m});
  const auto a = w.add_particle({0.0, 0.0, 0.0}, r, 0);
  const auto b = w.add_particle({2.0 * r + 1e-9, 0.0, 0.0}, r, 0);
  w.particles().set_velocity(a, {0.5 * v0, 0.0, 0.0});
  w.particles().set_velocity(b, {-0.5 * v0, 0.0, 0.0});
  std::size_t in_contact = 0;
  bool started = false;
  for (int k = 0; k < 2000000; ++k) {
    w.step();
    if (w.contact_count() == 1) {
      started = true;
      ++in_contact;
    } else if (started) {
      break;
    }
  }
  const auto& p = w.particles();
  return {static_cast<double>(in_contact) * dt, (p.vx[b] - p.vx[a]) / v0};
}

}  // namespace

TEST_CASE("Hertz-Mindlin coefficients: E*, G*, R* mix as in LAMMPS granular; the pair and wall rule") {
  const Material a = hertz_material(70e9, 0.25), b = hertz_material(200e9, 0.3);
  const HertzConstants h = hertz_constants(a, 1e-3, b, 0.5e-3);
  CHECK(h.e_star == doctest::Approx(1.0 / ((1 - 0.0625) / 70e9 + (1 - 0.09) / 200e9)));
  CHECK(h.g_star == doctest::Approx(1.0 / (2 * 1.75 * 1.25 / 70e9 + 2 * 1.7 * 1.3 / 200e9)));
  CHECK(h.r_star == doctest::Approx(1e-3 * 0.5e-3 / 1.5e-3));
  const HertzConstants w = hertz_constants_rigid(a, 1e-3);
  CHECK(w.e_star == doctest::Approx(70e9 / (1 - 0.0625)));
  CHECK(w.r_star == 1e-3);
  CHECK(pair_contact_model(a, b) == ContactModel::kHertzMindlin);
  CHECK(pair_contact_model(a, simple_material()) == ContactModel::kLinear);
  const ContactSetup c = make_contact(a, 1e-3, b, 0.5e-3, 2.0, {10.0, -1.0});
  CHECK(c.c.kn == doctest::Approx(4.0 / 3.0 * h.e_star * std::sqrt(h.r_star)));
  CHECK(c.c.ks == doctest::Approx(8.0 * h.g_star * std::sqrt(h.r_star)));
  CHECK(c.c.damp_n == doctest::Approx(2.0 * 10.0 * std::sqrt(h.r_star)));
  CHECK(c.c.damp_t == doctest::Approx(2.0 * 5.0 * std::sqrt(h.r_star)));  // LAMMPS NULL = γ_n / 2
}

TEST_CASE("Hertz normal force: F = 4/3 E* sqrt(R*) delta^1.5 in a World, within 1 %") {
  const Material m = hertz_material();
  const double r = 1e-3;
  const HertzConstants h = hertz_constants(m, r, m, r);
  for (double delta : {1e-7, 1e-6, 1e-5}) {
    World w(free_settings(1e-9), {m});
    w.add_particle({0.0, 0.0, 0.0}, r, 0, kFlagFixed);
    w.add_particle({2.0 * r - delta, 0.0, 0.0}, r, 0, kFlagFixed);
    w.step();
    const double f = w.particles().fx[1];
    CAPTURE(delta);
    CHECK(f ==
          doctest::Approx(4.0 / 3.0 * h.e_star * std::sqrt(h.r_star) * std::pow(delta, 1.5)).epsilon(0.01));
    double k = 0.0;
    w.for_each_contact([&](const ContactInfo& ci) { k = ci.normal_stiffness; });
    CHECK(k == doctest::Approx(2.0 * h.e_star * std::sqrt(h.r_star * delta)).epsilon(1e-9));
  }
}

TEST_CASE("Hertz impact: duration 2.87 (m*^2 / (R* E*^2 v))^(1/5) and elastic rebound, within 1 %") {
  const Material m = hertz_material();
  const double r = 1e-3, v0 = 0.5;
  const HertzConstants h = hertz_constants(m, r, m, r);
  const double mstar = 0.5 * sphere_mass(m.density, r);
  const double t_c = 2.868 * std::pow(mstar * mstar / (h.r_star * h.e_star * h.e_star * v0), 0.2);
  const Impact imp = head_on(m, r, v0, 0.0, t_c / 4000.0);
  CHECK(imp.duration == doctest::Approx(t_c).epsilon(0.01));
  CHECK(imp.restitution == doctest::Approx(1.0).epsilon(0.01));
}

TEST_CASE(
    "Hertz impact with the gran/hertz/history dashpot: restitution of Schwager & Poeschel, within 1 %") {
  // m* δ'' = −K δ^{3/2} − c √δ δ', K = (4/3) E* √R*, c = m* γ_n √R*: with ρ = K/m*, A = c/K the
  // restitution is e = 1 − C1 A ρ^{2/5} v^{1/5} + C2 A² ρ^{4/5} v^{2/5} + …, C1 = 1.15344, C2 = 0.79826
  // (Schwager & Pöschel, Phys. Rev. E 78, 051304, 2008). C1 is the first-order dissipation on the elastic
  // path, 2 c v δ_max^{3/2} (2/5) B(3/5, 3/2) / (m* v²) with δ_max = (5 m* v²/(4K))^{2/5}.
  const Material m = hertz_material();
  const double r = 1e-3, v0 = 0.5;
  const HertzConstants h = hertz_constants(m, r, m, r);
  const double mstar = 0.5 * sphere_mass(m.density, r);
  const double K = 4.0 / 3.0 * h.e_star * std::sqrt(h.r_star);
  const double t_c = 2.868 * std::pow(mstar * mstar / (h.r_star * h.e_star * h.e_star * v0), 0.2);
  const double beta = std::tgamma(0.6) * std::tgamma(1.5) / std::tgamma(2.1);
  CHECK(0.8 * beta * std::pow(1.25, 0.6) ==
        doctest::Approx(1.15344).epsilon(1e-4));  // C1 from first principles
  for (double gamma_n : {6e8, 1.5e9}) {
    const double A = mstar * gamma_n * std::sqrt(h.r_star) / K;
    const double x = A * std::pow(K / mstar, 0.4) * std::pow(v0, 0.2);
    const double e = 1.0 - 1.15344 * x + 0.79826 * x * x;
    const Impact imp = head_on(m, r, v0, gamma_n, t_c / 4000.0);
    CAPTURE(gamma_n);
    CAPTURE(x);
    CHECK(imp.restitution < 0.98);
    CHECK(imp.restitution == doctest::Approx(e).epsilon(0.01));
  }
}

TEST_CASE("Mindlin tangential law: k_t = 8 G* sqrt(R* delta) per unit slip, capped at mu F_n") {
  const Material m = hertz_material(70e9, 0.25, 0.3);
  const double r = 1e-3, delta = 1e-6;
  const ContactSetup c = make_contact(m, r, m, r, 0.0, {});
  const HertzConstants h = hertz_constants(m, r, m, r);
  PairGeom g{};
  g.nx = 1.0;
  g.overlap = delta;
  g.da = g.db = r - 0.5 * delta;
  g.ty = 1e-3;  // slip rate of B along +y [m/s]
  const double dt = 1e-9;
  Vec3 hist{};
  PairForce out;
  hertz_mindlin_contact(g, c.c, hist, out, dt);
  CHECK(hist.y == doctest::Approx(1e-12));
  CHECK(out.f.y == doctest::Approx(-8.0 * h.g_star * std::sqrt(h.r_star * delta) * 1e-12).epsilon(1e-12));
  CHECK(out.tj.z == doctest::Approx(-g.db * out.f.y).epsilon(1e-12));  // −d_B (n × F_s)
  const double fn = out.f.x;
  for (int k = 0; k < 40000; ++k) hertz_mindlin_contact(g, c.c, hist, out, 10.0 * dt);  // slip 4e-7 m
  CHECK(-out.f.y == doctest::Approx(0.3 * fn).epsilon(1e-12));  // sliding: |F_s| = μ F_n
  // The history is reset to the capped force: one step back makes |F_s| fall below the cap.
  g.ty = -1e-3;
  hertz_mindlin_contact(g, c.c, hist, out, dt);
  CHECK(-out.f.y < 0.3 * fn);
}

TEST_CASE("Hertz sphere on a rigid wall: F = 4/3 E/(1 - nu^2) sqrt(R) delta^1.5") {
  const Material m = hertz_material();
  const double r = 1e-3, delta = 1e-6;
  World w(free_settings(1e-9), {m});
  Wall wall;
  wall.point = {0.0, 0.0, 0.0};
  wall.normal = {0.0, 0.0, 1.0};
  wall.kn = 1.0;  // applies to linear contacts only
  w.add_wall(wall);
  w.add_particle({0.0, 0.0, r - delta}, r, 0, kFlagFixed);
  w.step();
  const double e_star = m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
  CHECK(w.particles().fz[0] ==
        doctest::Approx(4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(delta, 1.5)).epsilon(1e-9));
  CHECK(w.wall_state(0).stiffness_sum == doctest::Approx(2.0 * e_star * std::sqrt(r * delta)).epsilon(1e-9));
}

TEST_CASE("contact_model in the material file: default linear, hertz-mindlin needs E and nu, mixed sets") {
  const std::string base =
      "[g]\ndensity = 2650\ncontact_modulus = 1e8\nkn_factor = 2\nks_factor = 2\nfriction = 0.5\n"
      "bond_modulus = 1e8\nbond_kn_factor = 1\nbond_ks_factor = 1\nbond_tensile_strength = 1e6\n"
      "bond_shear_strength = 1e6\nbond_radius_multiplier = 1\n";
  CHECK(parse_materials(base, "t").front().contact_model == ContactModel::kLinear);
  const auto h = parse_materials(
      base + "contact_model = \"hertz-mindlin\"\nyoungs_modulus = 7e10\npoisson_ratio = 0.2\n", "t");
  CHECK(h.front().contact_model == ContactModel::kHertzMindlin);
  CHECK(h.front().youngs_modulus == 7e10);
  CHECK_THROWS_WITH_AS(parse_materials(base + "contact_model = hertz-mindlin\nyoungs_modulus = 7e10\n", "t"),
                       doctest::Contains("poisson_ratio"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_materials(base + "contact_model = hertz\n", "t"),
                       doctest::Contains("linear, hertz-mindlin"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      parse_materials(base + "contact_model = hertz-mindlin\nyoungs_modulus = 7e10\npoisson_ratio = 0.5\n",
                      "t"),
      doctest::Contains("poisson_ratio"), std::invalid_argument);
  // A Hertz–Mindlin material meeting a linear one needs its linear contact modulus.
  Material hz = hertz_material();
  hz.contact_modulus = 0.0;
  CHECK_NOTHROW(World(free_settings(1e-9), {hz}));
  CHECK_THROWS_WITH_AS(World(free_settings(1e-9), {hz, simple_material()}),
                       doctest::Contains("contact_modulus"), std::invalid_argument);
}
