// The running kernel is the documented law: two real World steps of isolated pairs at random geometry and
// velocities (contact only, bonded and touching, bonded across a gap, loose bonds beyond the list's reach;
// dashpots on; sliding and sticking; bonds breaking in tension and in shear) give, per particle, exactly
// the force and torque of the law functions (contact_law.hpp, parallel_bond.hpp), and those agree to
// round-off with a plain reference written here from the documented formulas (P&C 2004 eq. 6-7, LAMMPS
// gran/hooke/history and gran/hertz/history). A change to a law in its header, or to how the kernel
// calls it, fails this test.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dem/dem_fixtures.hpp"
#include "dem_engine/contact_law.hpp"
#include "dem_engine/parallel_bond.hpp"
#include "dem_engine/world.hpp"

using namespace chanfrac::dem;
using chanfrac::dem::test::free_settings;
using chanfrac::dem::test::simple_material;

namespace {

// ---- the plain reference (Vec3 arithmetic, straight from the doc comments) ---------------------------
struct RefGeom {
  Vec3 n, vt;
  double overlap, da, db, vn, spin;
};
RefGeom ref_geom(const SphereKin& a, const SphereKin& b) {
  const Vec3 d{b.x - a.x, b.y - a.y, b.z - a.z};
  RefGeom g;
  const double r = norm(d);
  g.n = d * (1.0 / r);
  g.overlap = a.r + b.r - r;
  g.da = a.r - 0.5 * g.overlap;
  g.db = b.r - 0.5 * g.overlap;
  const Vec3 wa{a.wx, a.wy, a.wz}, wb{b.wx, b.wy, b.wz};
  const Vec3 vrel = Vec3{b.vx, b.vy, b.vz} - Vec3{a.vx, a.vy, a.vz} - cross(g.da * wa + g.db * wb, g.n);
  g.vn = dot(vrel, g.n);
  g.vt = vrel - g.vn * g.n;
  g.spin = 0.5 * dot(wa + wb, g.n);
  return g;
}
Vec3 ref_rotate(const Vec3& h, const Vec3& n, double theta) {
  if (dot(h, h) == 0.0) return h;
  Vec3 p = h - dot(h, n) * n;
  if (dot(p, p) > 0.0) p = p * (norm(h) / norm(p));
  return p + theta * cross(n, p);
}
PairForce ref_at_contact(const RefGeom& g, double fn, const Vec3& fs, const Vec3& moment) {
  const Vec3 c = cross(g.n, fs);
  return {fn * g.n + fs, -g.da * c - moment, -g.db * c + moment};
}
PairForce ref_contact(const RefGeom& g, ContactModel model, const ContactCoefficients& k, Vec3& h,
                      double dt) {
  const double a = model == ContactModel::kHertzMindlin ? std::sqrt(g.overlap) : 1.0;
  const double fn = std::max(0.0, a * (k.kn * g.overlap - k.damp_n * g.vn));
  Vec3 fs;
  if (model == ContactModel::kHertzMindlin) {  // h = tangential displacement
    h = ref_rotate(h, g.n, g.spin * dt) + dt * g.vt;
    fs = -a * (k.ks * h + k.damp_t * g.vt);
    if (norm(fs) > k.mu * fn) {
      fs = fs * (k.mu * fn / norm(fs));
      h = -1.0 / k.ks * (fs * (1.0 / a) + k.damp_t * g.vt);
    }
  } else {  // h = spring force
    h = ref_rotate(h, g.n, g.spin * dt) - k.ks * dt * g.vt;
    fs = h - k.damp_t * g.vt;
    if (norm(fs) > k.mu * fn) {
      fs = fs * (k.mu * fn / norm(fs));
      h = fs + k.damp_t * g.vt;
    }
  }
  return ref_at_contact(g, fn, fs, {});
}
/// Returns the mode after the step; the load is updated in place.
BondFailureMode ref_bond(const RefGeom& g, const BondParams& p, BondLoad& l, const Vec3& w, double dt) {
  l.fn -= p.kn * p.area * g.vn * dt;
  l.fs = ref_rotate(l.fs, g.n, g.spin * dt) - p.ks * p.area * dt * g.vt;
  const double wn = dot(w, g.n);
  l.twist -= p.ks * p.polar * wn * dt;
  l.bend = ref_rotate(l.bend, g.n, g.spin * dt) - p.kn * p.inertia * dt * (w - wn * g.n);
  const double sigma = -l.fn / p.area + norm(l.bend) * p.radius / p.inertia;
  const double tau = norm(l.fs) / p.area + std::abs(l.twist) * p.radius / p.polar;
  if (sigma >= p.tensile_strength) return BondFailureMode::kTension;
  if (tau >= p.shear_strength) return BondFailureMode::kShear;
  return BondFailureMode::kIntact;
}

// ---- the set-up ---------------------------------------------------------------------------------------
struct PairCase {
  std::size_t a = 0, b = 0;
  int bond = -1;  ///< bond index or −1
  Vec3 h{};       ///< contact history as the laws carry it
};

std::vector<Material> materials(bool hertz) {
  std::vector<Material> set;
  // Strong bonds, then bonds weak in tension, then weak in shear (peak stresses here are ~1e3 Pa).
  for (double st : {1e30, 400.0, 900.0, 1700.0, 1e30, 1e30, 1e30}) set.push_back(simple_material(0.4, st));
  const double ss[] = {1e30, 1e30, 1e30, 1e30, 400.0, 900.0, 1700.0};
  for (std::size_t k = 0; k < set.size(); ++k) {
    set[k].bond_shear_strength = ss[k];
    set[k].name = std::string(1, static_cast<char>('a' + k));
    if (hertz) {
      set[k].contact_model = ContactModel::kHertzMindlin;
      set[k].youngs_modulus = 1e8 * (1.0 + 0.1 * static_cast<double>(k));
      set[k].poisson_ratio = 0.2;
    }
  }
  return set;
}

SphereKin kin_of(const World& w, std::size_t i) {
  const auto& p = w.particles();
  return {p.x[i],  p.y[i], p.z[i],  p.radius[i], p.vx[i], p.vy[i],
          p.vz[i], 0.0,    p.wx[i], p.wy[i],     p.wz[i], 0.0};
}

/// What the laws say pair c does in the next step of w (histories and loads advanced), and what the
/// reference says (its own copies); the bond mode after the step goes to mode / ref_mode.
struct Expected {
  PairForce law{}, ref{};
  BondFailureMode mode = BondFailureMode::kIntact, ref_mode = BondFailureMode::kIntact;
  bool sliding = false;  ///< the contact is at its Coulomb limit
};
Expected predict(const World& w, PairCase& c, Vec3& ref_h, BondLoad& ref_load, double dt) {
  Expected e;
  const SphereKin ka = kin_of(w, c.a), kb = kin_of(w, c.b);
  const double dx = kb.x - ka.x, dy = kb.y - ka.y, dz = kb.z - ka.z;
  const PairGeom g = sphere_pair_geom(ka, kb, dx * dx + dy * dy + dz * dz, dx, dy, dz);
  const RefGeom rg = ref_geom(ka, kb);
  const auto& mats = w.materials();
  const auto& p = w.particles();
  const Material& ma = mats[p.material[c.a]];
  const Material& mb = mats[p.material[c.b]];
  const double meff = effective_mass(p.mass[c.a], p.mass[c.b]);
  const ContactSetup cs = make_contact(ma, p.radius[c.a], mb, p.radius[c.b], meff, w.settings().damping);
  bool any = false;
  if (g.overlap > 0.0) {
    contact_force(cs.model, g, cs.c, c.h, e.law, dt);
    e.ref = ref_contact(rg, cs.model, cs.c, ref_h, dt);
    any = true;
    const double fn = dot(e.law.f, rg.n);
    const Vec3 ft = e.law.f - fn * rg.n;
    e.sliding = c.bond < 0 && norm(ft) >= cs.c.mu * fn * (1.0 - 1e-9);
  } else {
    c.h = ref_h = {};
  }
  if (c.bond >= 0 && w.bonds().state[static_cast<std::size_t>(c.bond)] == BondFailureMode::kIntact) {
    const auto m = static_cast<std::size_t>(c.bond);
    const BondParams& bp = w.bonds().params[m];
    BondLoad l = w.bonds().load(m);
    bond_load_update(g, bp, l, kb.wx - ka.wx, kb.wy - ka.wy, kb.wz - ka.wz, dt);
    e.mode = bond_failure(bp, l);
    e.ref_mode = ref_bond(rg, bp, ref_load, {kb.wx - ka.wx, kb.wy - ka.wy, kb.wz - ka.wz}, dt);
    if (e.mode == BondFailureMode::kIntact) {
      PairForce fb;
      bond_force(g, l, fb);
      const Vec3 moment = ref_load.twist * rg.n + ref_load.bend;
      const PairForce rb = ref_at_contact(rg, ref_load.fn, ref_load.fs, moment);
      if (any) {
        e.law.f += fb.f, e.law.ti += fb.ti, e.law.tj += fb.tj;
        e.ref.f += rb.f, e.ref.ti += rb.ti, e.ref.tj += rb.tj;
      } else {
        e.law = fb;
        e.ref = rb;
      }
    }
  }
  return e;
}

void check_close(const Vec3& a, const Vec3& b, double scale, double tol) {
  CHECK(std::abs(a.x - b.x) <= tol * scale);
  CHECK(std::abs(a.y - b.y) <= tol * scale);
  CHECK(std::abs(a.z - b.z) <= tol * scale);
}

void kernel_is_law(bool hertz) {
  WorldSettings s = free_settings(1e-7);
  s.damping = {2e4, -1.0};
  s.parallel_blocks = 3;
  World w(s, materials(hertz));
  std::mt19937_64 rng(hertz ? 11 : 5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  const double r = 1e-3;
  std::vector<PairCase> cases;
  for (int k = 0; k < 120; ++k) {
    const int kind = k % 4;  // 0 contact only, 1 bonded touching, 2 bonded gap (fused), 3 loose bond
    const Vec3 x0{0.01 * (k % 10), 0.01 * (k / 10), 0.0};
    Vec3 n{u(rng), u(rng), u(rng)};
    n = n * (1.0 / norm(n));
    const double ra = r * (1.0 + 0.2 * u(rng)), rb = r * (1.0 + 0.2 * u(rng));
    const double overlap = kind == 3   ? -0.5 * r
                           : kind == 2 ? -0.05 * r * u01(rng)
                                       : r * std::pow(10.0, -7.0 + 5.0 * u01(rng));  // 1e-10 .. 1e-5 m
    const auto mat = static_cast<std::uint16_t>(kind == 0 ? 0 : 1 + (k / 4) % 6);
    PairCase c;
    c.a = w.add_particle(x0, ra, mat);
    c.b = w.add_particle(x0 + (ra + rb - overlap) * n, rb, mat);
    for (std::size_t i : {c.a, c.b}) {
      w.particles().set_velocity(i, {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)});
      w.particles().set_spin(i, {100.0 * u(rng), 100.0 * u(rng), 100.0 * u(rng)});
    }
    if (kind != 0) c.bond = static_cast<int>(w.add_bond(c.a, c.b));
    cases.push_back(c);
  }
  std::vector<Vec3> ref_h(cases.size());
  std::vector<BondLoad> ref_load(cases.size());
  std::size_t tension = 0, shear = 0, sliding = 0;  // over both steps
  for (int step = 0; step < 2; ++step) {
    std::vector<Expected> ex;
    for (std::size_t q = 0; q < cases.size(); ++q)
      ex.push_back(predict(w, cases[q], ref_h[q], ref_load[q], 1e-7));
    w.step();
    const auto& p = w.particles();
    for (std::size_t q = 0; q < cases.size(); ++q) {
      const PairCase& c = cases[q];
      const Expected& e = ex[q];
      CAPTURE(step);
      CAPTURE(q);
      const Vec3 fb{p.fx[c.b], p.fy[c.b], p.fz[c.b]}, fa{p.fx[c.a], p.fy[c.a], p.fz[c.a]};
      const Vec3 tb{p.tx[c.b], p.ty[c.b], p.tz[c.b]}, ta{p.tx[c.a], p.ty[c.a], p.tz[c.a]};
      const double fs = norm(e.law.f) + 1e-30, ts = norm(e.law.ti) + norm(e.law.tj) + 1e-30;
      // The kernel against the law functions: the same operations, so round-off at most.
      check_close(fb, e.law.f, fs, 1e-14);
      check_close(fa, -e.law.f, fs, 1e-14);
      check_close(tb, e.law.tj, ts, 1e-14);
      check_close(ta, e.law.ti, ts, 1e-14);
      // The law functions against the reference.
      check_close(e.law.f, e.ref.f, fs, 1e-9);
      check_close(e.law.ti, e.ref.ti, ts, 1e-9);
      check_close(e.law.tj, e.ref.tj, ts, 1e-9);
      CHECK(e.mode == e.ref_mode);
      if (c.bond >= 0) {
        const auto m = static_cast<std::size_t>(c.bond);
        if (e.mode != BondFailureMode::kIntact && step == 1) {
          CHECK(w.bonds().state[m] == e.mode);
        }
        if (w.bonds().state[m] == BondFailureMode::kIntact) {
          const BondLoad l = w.bonds().load(m);
          CHECK(std::abs(l.fn - ref_load[q].fn) <= 1e-9 * (std::abs(l.fn) + 1e-30));
          CHECK(std::abs(l.twist - ref_load[q].twist) <= 1e-9 * (std::abs(l.twist) + 1e-30));
        }
      }
      tension += e.mode == BondFailureMode::kTension;
      shear += e.mode == BondFailureMode::kShear;
      sliding += e.sliding;
    }
  }
  // The cases exercised what they are meant to: failures of both kinds.
  CHECK(tension > 0);
  CHECK(shear > 0);
  CHECK(w.tensile_failure_count() > 0);
  CHECK(w.shear_failure_count() > 0);
  CHECK(sliding > 0);
}

}  // namespace

TEST_CASE("kernel = law: one real step of random pairs, linear contacts and parallel bonds") {
  kernel_is_law(false);
}

TEST_CASE("kernel = law: one real step of random pairs, Hertz-Mindlin contacts and parallel bonds") {
  kernel_is_law(true);
}
