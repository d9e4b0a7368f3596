// One explicit time step.
//  1. pack the kinematics into an AoS copy and initialise the per-particle accumulators (parallel);
//  2. contact and bond kernels: with one thread they add straight into the accumulators in pair order;
//     with more threads they write per-pair slots that each particle then gathers in the same order
//     (pair index ascending, then bonds), so the sums and hence the trajectories are bitwise identical;
//  3. wall contacts and servo (serial, fixed order);
//  4. leapfrog update with local damping (parallel).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem {
namespace {


inline double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

/// Relative kinematics of a pair at its contact point (centre line, middle of the overlap or gap).
struct PairGeom {
  Vec3 n;
  double overlap;
  double da, db;  ///< lever arms from the centres to the contact point
  double vn;      ///< separation rate (v_rel · n)
  Vec3 vt;        ///< tangential relative velocity of B w.r.t. A
  double spin;    ///< ½ (ω_A + ω_B) · n
};

inline PairGeom pair_geom(const KinRec& a, const KinRec& b, double r, const Vec3& d) {
  PairGeom g;
  g.n = d * (1.0 / r);
  g.overlap = a.r + b.r - r;
  g.da = a.r - 0.5 * g.overlap;
  g.db = b.r - 0.5 * g.overlap;
  const Vec3 arm{g.da * a.wx + g.db * b.wx, g.da * a.wy + g.db * b.wy, g.da * a.wz + g.db * b.wz};
  const Vec3 vrel = Vec3{b.vx - a.vx, b.vy - a.vy, b.vz - a.vz} - cross(arm, g.n);
  g.vn = dot(vrel, g.n);
  g.vt = vrel - g.vn * g.n;
  g.spin = 0.5 * ((a.wx + b.wx) * g.n.x + (a.wy + b.wy) * g.n.y + (a.wz + b.wz) * g.n.z);
  return g;
}

/// Result of one interaction: force on j, torques on i and j.
struct PairResult {
  Vec3 f, ti, tj;
};

inline void store(PairOut& o, const PairResult& r) {
  o.f[0] = r.f.x;
  o.f[1] = r.f.y;
  o.f[2] = r.f.z;
  o.ti[0] = r.ti.x;
  o.ti[1] = r.ti.y;
  o.ti[2] = r.ti.z;
  o.tj[0] = r.tj.x;
  o.tj[1] = r.tj.y;
  o.tj[2] = r.tj.z;
}

inline void accumulate(Acc* acc, std::uint32_t i, std::uint32_t j, const PairResult& r) {
  Acc& a = acc[i];
  Acc& b = acc[j];
  a.f[0] -= r.f.x;
  a.f[1] -= r.f.y;
  a.f[2] -= r.f.z;
  a.t[0] += r.ti.x;
  a.t[1] += r.ti.y;
  a.t[2] += r.ti.z;
  b.f[0] += r.f.x;
  b.f[1] += r.f.y;
  b.f[2] += r.f.z;
  b.t[0] += r.tj.x;
  b.t[1] += r.tj.y;
  b.t[2] += r.tj.z;
}

/// Linear contact of one neighbour pair (contact_law.hpp). Returns false if the pair does not touch.
[[gnu::always_inline]] inline bool contact_kernel(const KinRec* kin, const std::array<Vec3, 27>& shift, PairSlot& s, PairResult& out,
                           double dt) {
  const KinRec& a = kin[s.i];
  const KinRec& b = kin[s.j];
  const Vec3& sh = shift[s.code];
  const Vec3 d{b.x + sh.x - a.x, b.y + sh.y - a.y, b.z + sh.z - a.z};
  const double r2 = dot(d, d);
  const double rs = a.r + b.r;
  if (r2 >= rs * rs) {
    s.hx = s.hy = s.hz = 0.0;
    return false;
  }
  const PairGeom g = pair_geom(a, b, std::sqrt(r2), d);
  const double fn = contact_normal_force(s.kn, g.overlap, s.damp_n, g.vn);
  Vec3 spring{s.hx, s.hy, s.hz};
  const Vec3 fs = contact_shear_update(spring, g.n, g.spin * dt, g.vt, s.ks, s.damp_t, s.mu * fn, dt);
  s.hx = spring.x;
  s.hy = spring.y;
  s.hz = spring.z;
  const Vec3 c = cross(g.n, fs);
  out.f = fn * g.n + fs;
  out.ti = -g.da * c;
  out.tj = -g.db * c;
  return true;
}

/// Parallel bond (parallel_bond.hpp). Returns 0 if broken before, 1 if it acts, 2 if it broke now.
[[gnu::always_inline]] inline int bond_kernel(const KinRec* kin, const std::array<Vec3, 27>& shift, BondArrays& b,
                       const std::uint8_t* codes, std::size_t m, PairResult& out, double dt) {
  if (b.state[m] != BondFailureMode::kIntact) return 0;
  const std::uint32_t i = b.a[m], j = b.b[m];
  const KinRec& ka = kin[i];
  const KinRec& kb = kin[j];
  const Vec3& sh = shift[codes[m]];
  const Vec3 d{kb.x + sh.x - ka.x, kb.y + sh.y - ka.y, kb.z + sh.z - ka.z};
  const PairGeom g = pair_geom(ka, kb, norm(d), d);
  const BondParams& p = b.params[m];
  const Vec3 rel_spin{kb.wx - ka.wx, kb.wy - ka.wy, kb.wz - ka.wz};
  const BondLoad l = bond_load_update(p, b.load(m), g.n, g.spin * dt, g.vn, g.vt, rel_spin, dt);
  b.fn[m] = l.fn;
  b.fsx[m] = l.fs.x;
  b.fsy[m] = l.fs.y;
  b.fsz[m] = l.fs.z;
  b.twist[m] = l.twist;
  b.bendx[m] = l.bend.x;
  b.bendy[m] = l.bend.y;
  b.bendz[m] = l.bend.z;
  const BondFailureMode mode = bond_failure(p, bond_peak_stress(p, l));
  if (mode != BondFailureMode::kIntact) {
    b.state[m] = mode;
    return 2;
  }
  const Vec3 c = cross(g.n, l.fs);
  const Vec3 moment = l.twist * g.n + l.bend;
  out.f = l.fn * g.n + l.fs;
  out.ti = -g.da * c - moment;
  out.tj = -g.db * c + moment;
  return 1;
}

inline void add_out(Acc& a, const PairOut& o, bool as_j) {
  if (as_j) {
    a.f[0] += o.f[0];
    a.f[1] += o.f[1];
    a.f[2] += o.f[2];
    a.t[0] += o.tj[0];
    a.t[1] += o.tj[1];
    a.t[2] += o.tj[2];
  } else {
    a.f[0] -= o.f[0];
    a.f[1] -= o.f[1];
    a.f[2] -= o.f[2];
    a.t[0] += o.ti[0];
    a.t[1] += o.ti[1];
    a.t[2] += o.ti[2];
  }
}

}  // namespace

int World::Impl::threads() const { return settings.threads > 0 ? settings.threads : omp_get_max_threads(); }

void World::Impl::wall_forces() {
  for (auto& st : wall_states) {
    st.force = {};
    st.stiffness_sum = 0.0;
    st.contacts = 0;
  }
  if (walls.empty()) return;
  const double dt = settings.timestep;
  const double gn = settings.damping.gamma_n;
  const double gt = settings.damping.gamma_t < 0.0 ? 0.5 * gn : settings.damping.gamma_t;
  for (auto& s : wall_slots) {
    const Wall& w = walls[s.wall];
    WallState& st = wall_states[s.wall];
    const std::size_t i = s.particle;
    const Vec3 x = p.position(i);
    const double dist = dot(x - w.point, w.normal);
    const double overlap = p.radius[i] - dist;
    s.overlap = overlap;
    if (overlap <= 0.0) {
      s.hx = s.hy = s.hz = s.fx = s.fy = s.fz = 0.0;
      continue;
    }
    const Vec3& n = w.normal;
    const Vec3 omega = p.spin(i);
    const Vec3 vrel = p.velocity(i) - dist * cross(omega, n) - w.velocity;
    const double vn = dot(vrel, n);
    const Vec3 vt = vrel - vn * n;
    const Material& mat = materials[p.material[i]];
    const double kn = series_stiffness(particle_normal_stiffness(mat, p.radius[i]), w.kn);
    const double ks = series_stiffness(particle_shear_stiffness(mat, p.radius[i]), w.ks);
    const double mu = std::min(mat.friction, w.friction);
    const double m = p.has(i, kFlagFixed) ? 0.0 : p.mass[i] * p.density_scale[i];
    const double fn = contact_normal_force(kn, overlap, m * gn, vn);
    Vec3 spring{s.hx, s.hy, s.hz};
    const Vec3 fs = contact_shear_update(spring, n, 0.5 * dot(omega, n) * dt, vt, ks, m * gt, mu * fn, dt);
    s.hx = spring.x;
    s.hy = spring.y;
    s.hz = spring.z;
    const Vec3 f = fn * n + fs;
    const Vec3 t = -dist * cross(n, fs);
    s.fx = f.x;
    s.fy = f.y;
    s.fz = f.z;
    Acc& a = acc[i];
    a.f[0] += f.x;
    a.f[1] += f.y;
    a.f[2] += f.z;
    a.t[0] += t.x;
    a.t[1] += t.y;
    a.t[2] += t.z;
    st.force -= f;
    st.stiffness_sum += kn;
    ++st.contacts;
  }
}

void World::Impl::update_walls() {
  const double dt = settings.timestep;
  const Vec3 g = settings.gravity;
  // Driven particles: what the rest of the assembly does to them loads their wall. Forces between
  // particles of the same platen cancel in the sum; the applied load and gravity are taken out.
  for (std::uint32_t i : driven) {
    const auto w = static_cast<std::size_t>(p.driver[i]);
    const Acc& a = acc[i];
    wall_states[w].force += Vec3{a.f[0] - p.ext_fx[i] - p.mass[i] * g.x, a.f[1] - p.ext_fy[i] - p.mass[i] * g.y,
                                 a.f[2] - p.ext_fz[i] - p.mass[i] * g.z};
    for (std::uint32_t q = pair_start[i]; q < pair_start[i + 1]; ++q) {
      const std::uint32_t k = pair_inc[q] >> 1U;
      const PairSlot& s = pairs[k];
      const std::uint32_t other = (pair_inc[q] & 1U) ? s.i : s.j;
      if (p.has(other, kFlagDriven) && p.driver[other] == p.driver[i]) continue;
      if (touch[k]) wall_states[w].stiffness_sum += s.kn;
    }
    for (std::uint32_t q = bond_start[i]; q < bond_start[i + 1]; ++q) {
      const std::size_t m = bond_inc[q] >> 1U;
      const std::uint32_t other = (bond_inc[q] & 1U) ? bonds.a[m] : bonds.b[m];
      if (p.has(other, kFlagDriven) && p.driver[other] == p.driver[i]) continue;
      if (bonds.state[m] == BondFailureMode::kIntact) {
        wall_states[w].stiffness_sum += bonds.params[m].kn * bonds.params[m].area;
      }
    }
  }
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    WallState& st = wall_states[w];
    st.stress = wl.servo.area > 0.0 ? -dot(st.force, wl.normal) / wl.servo.area : 0.0;
    if (!wl.servo.enabled) continue;
    const double err = wl.servo.target_stress - st.stress;
    double vn = 0.0;
    if (st.stiffness_sum > 0.0) {
      vn = wl.servo.relaxation * wl.servo.area * err / (st.stiffness_sum * dt);
    } else {
      vn = err > 0.0 ? wl.servo.max_speed : (err < 0.0 ? -wl.servo.max_speed : 0.0);
    }
    vn = std::clamp(vn, -wl.servo.max_speed, wl.servo.max_speed);
    wl.velocity = wl.velocity - dot(wl.velocity, wl.normal) * wl.normal + vn * wl.normal;
  }
}

void World::Impl::step_once() {
  const double dt = settings.timestep;
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("World::step: timestep = " + std::to_string(dt) + " s must be in (0, inf)");
  }
  if (need_rebuild) rebuild();
  const std::size_t n = p.size();
  const std::size_t np = pairs.size();
  const std::size_t nb = bonds.size();
  const int nt = threads();
  const bool direct = nt == 1;
  if (!direct && pair_out.size() != np) pair_out.assign(np, PairOut{});
  if (!direct && bond_out.size() != nb) bond_out.assign(nb, PairOut{});
  if (thread_failed.size() < static_cast<std::size_t>(nt)) thread_failed.resize(static_cast<std::size_t>(nt));
  for (auto& v : thread_failed) v.clear();
  const double alpha = settings.local_damping;
  const Vec3 g = settings.gravity;
  const double half_skin2 = 0.25 * skin_used * skin_used;
  double maxd2 = 0.0;
  PairSlot* const ps = pairs.data();
  PairOut* const po = pair_out.data();
  PairOut* const bo = bond_out.data();
  std::uint8_t* const tc = touch.data();
  KinRec* const kn = kin.data();
  Acc* const ac = acc.data();
  const std::uint8_t* const codes = bond_code.data();
  const auto& sh = shift;
  Vec3* const pf = pair_f.data();
  Vec3* const bf = bond_f.data();
  last_direct = direct;

#pragma omp parallel num_threads(nt)
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      kn[i] = KinRec{p.x[i], p.y[i], p.z[i], p.radius[i], p.vx[i], p.vy[i], p.vz[i], 0.0,
                     p.wx[i], p.wy[i], p.wz[i], 0.0};
      const double mi = p.mass[i];
      ac[i] = Acc{{p.ext_fx[i] + mi * g.x, p.ext_fy[i] + mi * g.y, p.ext_fz[i] + mi * g.z},
                  {p.ext_tx[i], p.ext_ty[i], p.ext_tz[i]}};
    }

    auto& failed = thread_failed[static_cast<std::size_t>(omp_get_thread_num())];
    if (direct) {
      PairResult r;
      for (std::size_t k = 0; k < np; ++k) {
        const bool on = contact_kernel(kn, sh, ps[k], r, dt);
        tc[k] = on ? 1 : 0;
        if (on) {
          pf[k] = r.f;
          accumulate(ac, ps[k].i, ps[k].j, r);
        }
      }
      for (std::size_t m = 0; m < nb; ++m) {
        const int st = bond_kernel(kn, sh, bonds, codes, m, r, dt);
        if (st == 1) {
          bf[m] = r.f;
          accumulate(ac, bonds.a[m], bonds.b[m], r);
        } else if (st == 2) {
          failed.push_back(static_cast<std::uint32_t>(m));
        }
      }
    } else {
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < np; ++k) {
        PairResult r;
        const bool on = contact_kernel(kn, sh, ps[k], r, dt);
        tc[k] = on ? 1 : 0;
        if (on) store(po[k], r);
      }
#pragma omp for schedule(static)
      for (std::size_t m = 0; m < nb; ++m) {
        PairResult r;
        const int st = bond_kernel(kn, sh, bonds, codes, m, r, dt);
        if (st == 1) {
          store(bo[m], r);
        } else if (st == 2) {
          failed.push_back(static_cast<std::uint32_t>(m));
        }
      }
      // Gather: every particle sums its own pairs, then its bonds, in ascending index order (the
      // order of the direct path), skipping pairs that carried no force.
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        Acc a = ac[i];
        for (std::uint32_t q = pair_start[i], e = pair_start[i + 1]; q < e; ++q) {
          const std::uint32_t inc = pair_inc[q];
          if (tc[inc >> 1U]) add_out(a, po[inc >> 1U], (inc & 1U) != 0);
        }
        for (std::uint32_t q = bond_start[i], e = bond_start[i + 1]; q < e; ++q) {
          const std::uint32_t inc = bond_inc[q];
          if (bonds.state[inc >> 1U] == BondFailureMode::kIntact) add_out(a, bo[inc >> 1U], (inc & 1U) != 0);
        }
        ac[i] = a;
      }
    }

#pragma omp single
    {
      std::size_t nfail = 0;
      for (const auto& v : thread_failed) nfail += v.size();
      if (nfail > 0) {
        std::vector<std::uint32_t> all;
        all.reserve(nfail);
        for (const auto& v : thread_failed) all.insert(all.end(), v.begin(), v.end());
        std::sort(all.begin(), all.end());
        for (std::uint32_t m : all) {
          const std::size_t a = bonds.a[m], b = bonds.b[m];
          const Vec3 d = p.position(b) + shift[bond_code[m]] - p.position(a);
          const double r = norm(d);
          const double overlap = p.radius[a] + p.radius[b] - r;
          const Vec3 pos = p.position(a) + (p.radius[a] - 0.5 * overlap) / r * d;
          const BondStress st = bond_peak_stress(bonds.params[m], bonds.load(m));
          failures.push_back({m, a, b, bonds.state[m], pos, time, steps, st.sigma, st.tau});
          if (bonds.state[m] == BondFailureMode::kTension) {
            ++tensile_failures;
          } else {
            ++shear_failures;
          }
        }
      }
      wall_forces();
      update_walls();
    }

#pragma omp for schedule(static) reduction(max : maxd2)
    for (std::size_t i = 0; i < n; ++i) {
      const Acc& a = ac[i];
      const double f0 = a.f[0], f1 = a.f[1], f2 = a.f[2], t0 = a.t[0], t1 = a.t[1], t2 = a.t[2];
      p.fx[i] = f0;
      p.fy[i] = f1;
      p.fz[i] = f2;
      p.tx[i] = t0;
      p.ty[i] = t1;
      p.tz[i] = t2;
      const std::uint8_t fl = p.flags[i];
      if (fl & kFlagFixed) continue;
      if (fl & kFlagDriven) {
        const Vec3 v = walls[static_cast<std::size_t>(p.driver[i])].velocity;
        p.vx[i] = v.x;
        p.vy[i] = v.y;
        p.vz[i] = v.z;
        p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
      } else {
        const double im = dt / (p.mass[i] * p.density_scale[i]);
        const double ii = dt / (p.inertia[i] * p.density_scale[i]);
        p.vx[i] += (f0 - alpha * std::abs(f0) * sgn(p.vx[i])) * im;
        p.vy[i] += (f1 - alpha * std::abs(f1) * sgn(p.vy[i])) * im;
        p.vz[i] += (f2 - alpha * std::abs(f2) * sgn(p.vz[i])) * im;
        p.wx[i] += (t0 - alpha * std::abs(t0) * sgn(p.wx[i])) * ii;
        p.wy[i] += (t1 - alpha * std::abs(t1) * sgn(p.wy[i])) * ii;
        p.wz[i] += (t2 - alpha * std::abs(t2) * sgn(p.wz[i])) * ii;
      }
      p.x[i] += p.vx[i] * dt;
      p.y[i] += p.vy[i] * dt;
      p.z[i] += p.vz[i] * dt;
      const double ddx = p.x[i] - rx[i], ddy = p.y[i] - ry[i], ddz = p.z[i] - rz[i];
      maxd2 = std::max(maxd2, ddx * ddx + ddy * ddy + ddz * ddz);
    }
  }

  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Vec3 dx = walls[w].velocity * dt;
    walls[w].point += dx;
    wall_states[w].displacement += dx;
    const Vec3 moved = walls[w].point - wall_ref[w];
    if (dot(moved, moved) > half_skin2) need_rebuild = true;
  }
  if (maxd2 > half_skin2) need_rebuild = true;
  time += dt;
  ++steps;
}

}  // namespace chanfrac::dem
