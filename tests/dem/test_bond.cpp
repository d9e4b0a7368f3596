// Parallel bond (Potyondy & Cundall 2004) against closed forms: failure in tension, shear, bending and
// twisting at the strength, the failure log, the bonded pair's oscillation frequency and a bonded
// chain cantilever against Euler–Bernoulli.
//
// Kinematic tests hold both particles with kFlagFixed (positions are not integrated) and prescribe
// their velocities and spins: the bond then sees a constant relative motion and its load grows
// exactly linearly in time, so the failure time has a closed form.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dem/dem_fixtures.hpp"
#include "dem_engine/parallel_bond.hpp"
#include "dem_engine/world.hpp"

using namespace chanfrac::dem;
using chanfrac::dem::test::free_settings;
using chanfrac::dem::test::simple_material;

namespace {

constexpr double kPi = std::numbers::pi;

/// Two spheres on the x axis, A at the origin, B at R_A + R_B + gap, bonded. Threads = 1.
World bonded_pair(const Material& m, double ra, double rb, double gap, std::uint8_t flags, double dt) {
  WorldSettings s = free_settings(dt);
  s.threads = 1;
  World w(s, {m});
  w.add_particle({0.0, 0.0, 0.0}, ra, 0, flags);
  w.add_particle({ra + rb + gap, 0.0, 0.0}, rb, 0, flags);
  w.add_bond(0, 1);
  return w;
}

/// Force of the bond on B (ContactInfo of the pair, contact + bond).
Vec3 pair_force(const World& w) {
  Vec3 f{};
  w.for_each_contact([&](const ContactInfo& c) { f = c.force; });
  return f;
}

/// Steps until the first bond failure (at most max_steps); returns the number of steps taken.
std::size_t run_to_failure(World& w, std::size_t max_steps, std::vector<BondLoad>* history = nullptr) {
  for (std::size_t s = 0; s < max_steps; ++s) {
    w.step();
    if (history != nullptr) history->push_back(w.bonds().load(0));
    if (!w.bond_failures().empty()) return s + 1;
  }
  return max_steps;
}

}  // namespace

TEST_CASE(
    "bond geometry: R = lambda min(R_A, R_B), A = pi R^2, I = pi R^4/4, J = pi R^4/2, k = E/(R_A+R_B)") {
  Material m = simple_material();
  m.bond_radius_multiplier = 0.8;
  m.bond_kn_factor = 2.6;
  const BondParams p = make_bond_params(m, 1e-3, m, 0.6e-3);
  const double rbar = 0.8 * 0.6e-3;
  CHECK(p.radius == doctest::Approx(rbar));
  CHECK(p.area == doctest::Approx(kPi * rbar * rbar));
  CHECK(p.inertia == doctest::Approx(kPi * std::pow(rbar, 4) / 4.0));
  CHECK(p.polar == doctest::Approx(kPi * std::pow(rbar, 4) / 2.0));
  CHECK(p.kn == doctest::Approx(2.6 * 1e8 / 1.6e-3));
  CHECK(p.ks == doctest::Approx(1e8 / 1.6e-3));
}

TEST_CASE(
    "bond pulled apart (kinematic): F = kn A u, breaks in tension when F/A reaches sigma_c; failure logged") {
  // Unequal radii and lambda = 0.8 so that R̄ = λ̄ min(R_A, R_B) is exercised. B separates at v.
  Material m = simple_material(0.5, 2e6);
  m.bond_radius_multiplier = 0.8;
  m.bond_shear_strength = 2e6;
  const double ra = 1e-3, rb = 0.6e-3, v = 1e-3;
  const double rbar = 0.8 * rb, area = kPi * rbar * rbar, kn = m.bond_modulus / (ra + rb);
  // Closed form: σ̄(t) = k̄_n v t; failure at t_c = σ̄_c / (k̄_n v). The load after step s has s increments.
  const double t_c = m.bond_tensile_strength / (kn * v);
  const double dt = t_c / 3000.3;
  World w = bonded_pair(m, ra, rb, 0.0, kFlagFixed, dt);
  w.particles().set_velocity(1, {v, 0.0, 0.0});
  const auto n_c = static_cast<std::size_t>(std::ceil(t_c / dt));
  REQUIRE(n_c > 1000);  // resolution better than 0.1 %
  std::vector<BondLoad> hist;
  const std::size_t steps = run_to_failure(w, 2 * n_c, &hist);
  REQUIRE(w.bond_failures().size() == 1);
  // Intact step before failure: force equals k̄_n A v t exactly, F/A just below σ̄_c.
  const BondLoad before = hist[steps - 2];
  CHECK(-before.fn == doctest::Approx(kn * area * v * static_cast<double>(steps - 1) * dt).epsilon(1e-9));
  CHECK(-before.fn / area < m.bond_tensile_strength);
  CHECK(-before.fn / area == doctest::Approx(m.bond_tensile_strength).epsilon(0.005));
  CHECK(static_cast<double>(steps) * dt == doctest::Approx(t_c).epsilon(0.005));
  const BondFailure& f = w.bond_failures()[0];
  CHECK(f.mode == BondFailureMode::kTension);
  CHECK(f.sigma >= m.bond_tensile_strength);
  CHECK(f.sigma == doctest::Approx(m.bond_tensile_strength).epsilon(0.005));
  CHECK(f.a == 0);
  CHECK(f.b == 1);
  CHECK(f.step == steps - 1);
  CHECK(f.time == doctest::Approx(static_cast<double>(steps - 1) * dt).epsilon(1e-9));
  // Contact point on the centre line, at R_A from A (the pair just touches: overlap 0).
  CHECK(f.position.x == doctest::Approx(ra).epsilon(1e-9));
  CHECK(std::abs(f.position.y) < 1e-15);
  CHECK(w.tensile_failure_count() == 1);
  CHECK(w.shear_failure_count() == 0);
  CHECK(w.intact_bond_count() == 0);
  // Broken: only the (non-touching) contact remains, so no force is transmitted.
  w.step();
  CHECK(norm(pair_force(w)) == 0.0);
}

TEST_CASE("bond beyond the neighbour list's reach (loose loop): F = kn A u and tension failure at sigma_c") {
  // A 5 mm gap is far beyond R_A + R_B + skin (skin 0.3 mm here), so the bond has no neighbour slot to be
  // fused into and runs in the engine's separate loop for such bonds; the law must be the same.
  Material m = simple_material(0.5, 2e6);
  m.bond_shear_strength = 2e6;
  const double r = 1e-3, gap_m = 5e-3, v_m_s = 1e-3;
  const double area_m2 = kPi * r * r, kn_Pa_m = m.bond_modulus / (2.0 * r);
  const double t_c_s = m.bond_tensile_strength / (kn_Pa_m * v_m_s);
  const double dt_s = t_c_s / 2000.3;
  World w = bonded_pair(m, r, r, gap_m, kFlagFixed, dt_s);
  w.particles().set_velocity(1, {v_m_s, 0.0, 0.0});
  std::vector<BondLoad> hist;
  const std::size_t steps = run_to_failure(w, 4000, &hist);
  REQUIRE(w.bond_failures().size() == 1);
  const BondLoad before = hist[steps - 2];
  CHECK(-before.fn ==
        doctest::Approx(kn_Pa_m * area_m2 * v_m_s * static_cast<double>(steps - 1) * dt_s).epsilon(1e-9));
  CHECK(static_cast<double>(steps) * dt_s == doctest::Approx(t_c_s).epsilon(0.005));
  CHECK(w.bond_failures()[0].mode == BondFailureMode::kTension);
  CHECK(w.bond_failures()[0].sigma == doctest::Approx(m.bond_tensile_strength).epsilon(0.005));
}

TEST_CASE("bond pulled apart by applied forces (free particles, quasi-static): breaks when F/A = sigma_c") {
  // A and B free, opposite applied forces ramped slowly with local damping 0.7: in equilibrium the bond
  // carries the applied force F(t), so failure must happen when F(t)/A = σ̄_c.
  Material m = simple_material(0.5, 1e30);
  m.bond_tensile_strength = 2e6;
  const double r = 1e-3, area = kPi * r * r;
  const double f_c = m.bond_tensile_strength * area;  // 6.28 N
  World w = bonded_pair(m, r, r, 0.0, kFlagNone, 0.0);
  w.set_timestep(0.1 * w.critical_timestep());
  w.set_local_damping(0.7);
  const std::size_t ramp = 40000;  // steps to reach F_c
  double f_applied = 0.0, f_bond_before = 0.0;
  std::size_t s = 0;
  for (; s < 2 * ramp && w.bond_failures().empty(); ++s) {
    f_bond_before = -w.bonds().load(0).fn;
    f_applied = f_c * static_cast<double>(s + 1) / static_cast<double>(ramp);
    w.particles().set_applied_force(0, {-f_applied, 0.0, 0.0});
    w.particles().set_applied_force(1, {f_applied, 0.0, 0.0});
    w.step();
  }
  REQUIRE(w.bond_failures().size() == 1);
  CHECK(w.bond_failures()[0].mode == BondFailureMode::kTension);
  CHECK(f_applied / area == doctest::Approx(m.bond_tensile_strength).epsilon(0.005));
  CHECK(f_bond_before / area == doctest::Approx(m.bond_tensile_strength).epsilon(0.005));
}

TEST_CASE("bond sheared (kinematic): F_s = ks A u, breaks in shear when F/A reaches tau_c") {
  Material m = simple_material(0.5, 3e6);  // σ̄_c = τ̄_c = 3 MPa (as in the paper's tables, equal)
  const double r = 1e-3, v = 1e-3;
  const double area = kPi * r * r, ks = m.bond_modulus / (2.0 * r);
  const double t_c = m.bond_shear_strength / (ks * v);
  const double dt = t_c / 3000.3;
  World w = bonded_pair(m, r, r, 0.0, kFlagFixed, dt);
  w.particles().set_velocity(1, {0.0, v, 0.0});
  const auto n_c = static_cast<std::size_t>(std::ceil(t_c / dt));
  REQUIRE(n_c > 1000);
  std::vector<BondLoad> hist;
  const std::size_t steps = run_to_failure(w, 2 * n_c, &hist);
  REQUIRE(w.bond_failures().size() == 1);
  const BondLoad before = hist[steps - 2];
  CHECK(-before.fs.y == doctest::Approx(ks * area * v * static_cast<double>(steps - 1) * dt).epsilon(1e-9));
  CHECK(before.fn == 0.0);  // no normal motion: no normal bond force
  const BondStress st = bond_peak_stress(make_bond_params(m, r, m, r), before);
  CHECK(st.tau == doctest::Approx(norm(before.fs) / area).epsilon(1e-12));
  CHECK(st.tau == doctest::Approx(m.bond_shear_strength).epsilon(0.005));
  CHECK(st.sigma == 0.0);
  CHECK(static_cast<double>(steps) * dt == doctest::Approx(t_c).epsilon(0.005));
  const BondFailure& f = w.bond_failures()[0];
  CHECK(f.mode == BondFailureMode::kShear);
  CHECK(f.tau == doctest::Approx(m.bond_shear_strength).epsilon(0.005));
  CHECK(f.position.x == doctest::Approx(r).epsilon(1e-9));
  CHECK(f.time == doctest::Approx(static_cast<double>(steps - 1) * dt).epsilon(1e-9));
  CHECK(w.shear_failure_count() == 1);
  CHECK(w.tensile_failure_count() == 0);
}

TEST_CASE("pure bending: M = kn I theta, peak stress M R/I, tension failure at sigma_c") {
  // Counter-rotation about y (ω_A = −ω, ω_B = +ω): no slip at the contact point (the lever arms cancel),
  // relative rotation θ = 2ω t about y ⟂ n, so M̄_bend = −k̄_n I θ and F̄_s = F̄_n = M̄_twist = 0.
  Material m = simple_material(0.5, 4e6);
  const double r = 1e-3, om = 0.5;
  const BondParams p = make_bond_params(m, r, m, r);
  const double theta_c = m.bond_tensile_strength * p.inertia / (p.kn * p.inertia * p.radius);  // σ_c/(k̄_n R̄)
  const double t_c = theta_c / (2.0 * om);
  const double dt = t_c / 3000.3;
  World w = bonded_pair(m, r, r, 0.0, kFlagFixed, dt);
  w.particles().set_spin(0, {0.0, -om, 0.0});
  w.particles().set_spin(1, {0.0, om, 0.0});
  const auto n_c = static_cast<std::size_t>(std::ceil(t_c / dt));
  REQUIRE(n_c > 1000);
  // Mid-way: moment and stress against the closed forms, torques on the particles.
  w.step(n_c / 2);
  const double t = static_cast<double>(n_c / 2) * dt;
  const double m_exp = p.kn * p.inertia * 2.0 * om * t;
  const BondLoad l = w.bonds().load(0);
  CHECK(l.bend.y == doctest::Approx(-m_exp).epsilon(1e-9));
  CHECK(std::abs(l.bend.x) + std::abs(l.bend.z) + std::abs(l.twist) < 1e-15 * m_exp);
  CHECK(norm(l.fs) == 0.0);
  CHECK(l.fn == 0.0);
  const BondStress st = bond_peak_stress(p, l);
  CHECK(st.sigma == doctest::Approx(m_exp * r / (kPi * std::pow(r, 4) / 4.0)).epsilon(1e-9));
  CHECK(st.tau == 0.0);
  CHECK(w.particles().torque(1).y == doctest::Approx(-m_exp).epsilon(1e-9));  // restoring on B
  CHECK(w.particles().torque(0).y == doctest::Approx(m_exp).epsilon(1e-9));
  CHECK(norm(w.particles().force(1)) < 1e-12 * m_exp / r);
  // Failure in tension (the extreme fibre) when M R̄/I reaches σ̄_c.
  const std::size_t more = run_to_failure(w, 2 * n_c);
  REQUIRE(w.bond_failures().size() == 1);
  CHECK(w.bond_failures()[0].mode == BondFailureMode::kTension);
  CHECK(w.bond_failures()[0].sigma == doctest::Approx(m.bond_tensile_strength).epsilon(0.005));
  CHECK(static_cast<double>(n_c / 2 + more) * dt == doctest::Approx(t_c).epsilon(0.005));
}

TEST_CASE("pure twisting: M = ks J theta, peak stress M R/J, shear failure at tau_c") {
  Material m = simple_material(0.5, 4e6);
  const double r = 1e-3, om = 0.5;
  const BondParams p = make_bond_params(m, r, m, r);
  const double t_c = m.bond_shear_strength / (p.ks * p.radius) / (2.0 * om);
  const double dt = t_c / 3000.3;
  World w = bonded_pair(m, r, r, 0.0, kFlagFixed, dt);
  w.particles().set_spin(0, {-om, 0.0, 0.0});
  w.particles().set_spin(1, {om, 0.0, 0.0});
  const auto n_c = static_cast<std::size_t>(std::ceil(t_c / dt));
  REQUIRE(n_c > 1000);
  w.step(n_c / 2);
  const double t = static_cast<double>(n_c / 2) * dt;
  const double m_exp = p.ks * p.polar * 2.0 * om * t;
  const BondLoad l = w.bonds().load(0);
  CHECK(l.twist == doctest::Approx(-m_exp).epsilon(1e-9));
  CHECK(norm(l.bend) == 0.0);
  CHECK(norm(l.fs) == 0.0);
  const BondStress st = bond_peak_stress(p, l);
  CHECK(st.tau == doctest::Approx(m_exp * r / (kPi * std::pow(r, 4) / 2.0)).epsilon(1e-9));
  CHECK(st.sigma == 0.0);
  CHECK(w.particles().torque(1).x == doctest::Approx(-m_exp).epsilon(1e-9));
  const std::size_t more = run_to_failure(w, 2 * n_c);
  REQUIRE(w.bond_failures().size() == 1);
  CHECK(w.bond_failures()[0].mode == BondFailureMode::kShear);
  CHECK(w.bond_failures()[0].tau == doctest::Approx(m.bond_shear_strength).epsilon(0.005));
  CHECK(static_cast<double>(n_c / 2 + more) * dt == doctest::Approx(t_c).epsilon(0.005));
}

TEST_CASE("combined tension and bending: sigma = -F/A + M R/I decides the failure") {
  Material m = simple_material(0.5, 4e6);
  m.bond_shear_strength = 1e30;
  const double r = 1e-3, v = 1e-3, om = 0.5;
  const BondParams p = make_bond_params(m, r, m, r);
  // σ̄(t) = k̄_n v t + k̄_n I 2ω t R̄/I = k̄_n t (v + 2ω R̄).
  const double t_c = m.bond_tensile_strength / (p.kn * (v + 2.0 * om * p.radius));
  const double dt = t_c / 3000.3;
  World w = bonded_pair(m, r, r, 0.0, kFlagFixed, dt);
  w.particles().set_velocity(1, {v, 0.0, 0.0});
  w.particles().set_spin(0, {0.0, -om, 0.0});
  w.particles().set_spin(1, {0.0, om, 0.0});
  const std::size_t steps = run_to_failure(w, 10000);
  REQUIRE(w.bond_failures().size() == 1);
  CHECK(w.bond_failures()[0].mode == BondFailureMode::kTension);
  CHECK(static_cast<double>(steps) * dt == doctest::Approx(t_c).epsilon(0.005));
}

namespace {

/// Period of the free oscillation of a bonded pair from the zero crossings of the separation rate.
double measured_period(World& w, std::size_t steps) {
  const auto& p = w.particles();
  double last_cross = -1.0, first_cross = -1.0;
  int crossings = 0;
  double prev = p.vx[1] - p.vx[0];
  for (std::size_t s = 0; s < steps; ++s) {
    w.step();
    const double cur = p.vx[1] - p.vx[0];
    if ((prev > 0.0) != (cur > 0.0)) {
      // linear interpolation of the crossing inside the step
      const double tc = w.time() - w.settings().timestep * cur / (cur - prev);
      if (first_cross < 0.0) {
        first_cross = tc;
      } else {
        last_cross = tc;
      }
      ++crossings;
    }
    prev = cur;
  }
  REQUIRE(crossings > 10);
  return 2.0 * (last_cross - first_cross) / static_cast<double>(crossings - 1);
}

}  // namespace

TEST_CASE("bonded pair oscillation: omega = sqrt(kn_bar A / m*) (bond only, contact never touches)") {
  // The pair is bonded across a gap larger than the amplitude, so the linear contact never engages and
  // the only axial stiffness is the bond's k̄_n A: ω = √(k̄_n A / m*), m* = m_A m_B / (m_A + m_B).
  const Material m = simple_material();
  const double r = 1e-3, gap = 2e-5, v0 = 1e-3;
  World w = bonded_pair(m, r, r, gap, kFlagNone, 0.0);
  const BondParams p = w.bonds().params[0];
  const double mstar = 0.5 * sphere_mass(m.density, r);
  const double omega = std::sqrt(p.kn * p.area / mstar);
  w.set_timestep(2.0 * kPi / omega / 200.0);
  w.particles().set_velocity(0, {-v0, 0.0, 0.0});
  w.particles().set_velocity(1, {v0, 0.0, 0.0});
  const double amplitude = 2.0 * v0 / omega;
  REQUIRE(amplitude < 0.5 * gap);
  const double period = measured_period(w, 200 * 20);
  CHECK(2.0 * kPi / period == doctest::Approx(omega).epsilon(0.01));
  CHECK(w.contact_count() == 0);
}

TEST_CASE("bonded touching pair: bilinear oscillator, bond + contact in compression, bond alone in tension") {
  // Initially touching (overlap 0): in compression the contact k_n acts in parallel with k̄_n A, in tension
  // only the bond (the contact carries no tension). Half a period in each regime:
  //   T = π √(m*/(k̄_n A + k_n)) + π √(m*/(k̄_n A)).
  const Material m = simple_material();
  const double r = 1e-3, v0 = 1e-3;
  World w = bonded_pair(m, r, r, 0.0, kFlagNone, 0.0);
  const BondParams p = w.bonds().params[0];
  const double kn = make_contact_params(m, r, m, r).kn;
  const double mstar = 0.5 * sphere_mass(m.density, r);
  const double t_exp =
      kPi * std::sqrt(mstar / (p.kn * p.area + kn)) + kPi * std::sqrt(mstar / (p.kn * p.area));
  w.set_timestep(t_exp / 400.0);
  w.particles().set_velocity(0, {v0, 0.0, 0.0});  // start in compression
  w.particles().set_velocity(1, {-v0, 0.0, 0.0});
  const double period = measured_period(w, 400 * 20);
  CHECK(period == doctest::Approx(t_exp).epsilon(0.01));
}

TEST_CASE("bonded chain cantilever: tip deflection P L^3 / (3 E I) within 5 %") {
  // N + 1 touching spheres along x bonded in a chain; sphere 0 is clamped (fixed, no spin), a load P acts
  // on the last one along −z. Each bond is a beam segment of length D = 2R with M = k̄_n I θ, k̄_n = Ē_c/D,
  // so the chain's bending stiffness is EI = k̄_n I D = Ē_c I (I = π R̄⁴/4) and L = N D.
  // (Discrete chain: δ = δ_EB (1 − 1/(4N²)); bond shear adds 3/(16 N²) δ_EB; both < 0.3 % at N = 10.)
  const Material m = simple_material();
  const double r = 1e-3;
  const std::size_t nb = 10;
  WorldSettings s = free_settings(0.0);
  s.threads = 1;
  s.local_damping = 0.7;
  World w(s, {m});
  for (std::size_t k = 0; k <= nb; ++k) {
    w.add_particle({2.0 * r * static_cast<double>(k), 0.0, 0.0}, r, 0, k == 0 ? kFlagFixed : kFlagNone);
  }
  for (std::size_t k = 0; k < nb; ++k) w.add_bond(k, k + 1);
  const BondParams p = w.bonds().params[0];
  const double ei = m.bond_modulus * p.inertia;
  const double len = 2.0 * r * static_cast<double>(nb);
  const double delta_eb_per_p = len * len * len / (3.0 * ei);
  const double load = 1e-3 * len / delta_eb_per_p;  // δ/L = 1e-3: small deflection
  w.particles().set_applied_force(nb, {0.0, 0.0, -load});
  w.set_timestep(0.2 * w.critical_timestep());
  w.apply_density_scaling(w.settings().timestep * 5.0);  // quasi-static: inertia irrelevant
  w.set_timestep(w.settings().timestep * 5.0);
  double prev = 0.0;
  for (int it = 0; it < 200; ++it) {
    w.step(2000);
    const double d = -w.particles().z[nb];
    if (it > 5 && std::abs(d - prev) < 1e-7 * d && w.unbalanced_force_ratio() < 1e-6) break;
    prev = d;
  }
  const double delta = -w.particles().z[nb];
  CHECK(w.unbalanced_force_ratio() < 1e-4);
  CHECK(delta == doctest::Approx(load * delta_eb_per_p).epsilon(0.05));
  // The discrete closed form is much tighter; keep it as a sharper check of the bond moment law.
  const double n = static_cast<double>(nb);
  CHECK(delta == doctest::Approx(load * delta_eb_per_p * (1.0 - 1.0 / (4.0 * n * n) + 3.0 / (16.0 * n * n)))
                     .epsilon(0.005));
  // Clamp moment = P L (reaction torque of the fixed sphere).
  CHECK(std::abs(w.particles().torque(0).y) == doctest::Approx(load * len).epsilon(0.01));
}
