// One explicit time step: pair and bond force kernels into per-pair slots (parallel), wall contacts
// (serial), then a per-particle gather in fixed order fused with the leapfrog update (parallel).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem {
namespace {

inline double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

/// Read-only particle arrays used by the kernels.
struct Kin {
  const double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *r;
};

/// Relative kinematics of a pair at its contact point (centre line, middle of the overlap/gap).
struct PairGeom {
  Vec3 n;
  double overlap;
  double da, db;   ///< lever arms from the centres to the contact point
  double vn;       ///< separation rate (v_rel · n)
  Vec3 vt;         ///< tangential relative velocity of B w.r.t. A
  double spin;     ///< ½ (ω_A + ω_B) · n
};

inline PairGeom pair_geom(const Kin& k, std::uint32_t i, std::uint32_t j, const Vec3& s, double r, const Vec3& d) {
  PairGeom g;
  const double inv = 1.0 / r;
  g.n = d * inv;
  g.overlap = k.r[i] + k.r[j] - r;
  g.da = k.r[i] - 0.5 * g.overlap;
  g.db = k.r[j] - 0.5 * g.overlap;
  (void)s;
  const Vec3 arm{g.da * k.wx[i] + g.db * k.wx[j], g.da * k.wy[i] + g.db * k.wy[j], g.da * k.wz[i] + g.db * k.wz[j]};
  const Vec3 vrel = Vec3{k.vx[j] - k.vx[i], k.vy[j] - k.vy[i], k.vz[j] - k.vz[i]} - cross(arm, g.n);
  g.vn = dot(vrel, g.n);
  g.vt = vrel - g.vn * g.n;
  g.spin = 0.5 * ((k.wx[i] + k.wx[j]) * g.n.x + (k.wy[i] + k.wy[j]) * g.n.y + (k.wz[i] + k.wz[j]) * g.n.z);
  return g;
}

inline void store(PairOut& o, const Vec3& f, const Vec3& ti, const Vec3& tj) {
  o.f[0] = f.x;
  o.f[1] = f.y;
  o.f[2] = f.z;
  o.ti[0] = ti.x;
  o.ti[1] = ti.y;
  o.ti[2] = ti.z;
  o.tj[0] = tj.x;
  o.tj[1] = tj.y;
  o.tj[2] = tj.z;
}

inline void store_zero(PairOut& o) { o = PairOut{}; }

/// Linear contact of one neighbour pair (contact_law.hpp): writes the force on j and both torques.
inline void contact_kernel(const Kin& k, const std::array<Vec3, 27>& shift, PairSlot& s, PairOut& o, double dt) {
  const Vec3 sh = shift[s.code];
  const Vec3 d{k.x[s.j] + sh.x - k.x[s.i], k.y[s.j] + sh.y - k.y[s.i], k.z[s.j] + sh.z - k.z[s.i]};
  const double r2 = dot(d, d);
  const double rs = k.r[s.i] + k.r[s.j];
  if (r2 >= rs * rs) {
    s.hx = s.hy = s.hz = 0.0;
    store_zero(o);
    return;
  }
  const PairGeom g = pair_geom(k, s.i, s.j, sh, std::sqrt(r2), d);
  const double fn = contact_normal_force(s.kn, g.overlap, s.damp_n, g.vn);
  Vec3 spring{s.hx, s.hy, s.hz};
  const Vec3 fs = contact_shear_update(spring, g.n, g.spin * dt, g.vt, s.ks, s.damp_t, s.mu * fn, dt);
  s.hx = spring.x;
  s.hy = spring.y;
  s.hz = spring.z;
  const Vec3 c = cross(g.n, fs);
  store(o, fn * g.n + fs, -g.da * c, -g.db * c);
}

/// Parallel bond (parallel_bond.hpp). Returns true if the bond broke this step.
inline bool bond_kernel(const Kin& k, const std::array<Vec3, 27>& shift, BondArrays& b,
                        const std::vector<std::uint8_t>& codes, std::size_t m, PairOut& o, double dt) {
  if (b.state[m] != BondFailureMode::kIntact) {
    store_zero(o);
    return false;
  }
  const std::uint32_t i = b.a[m], j = b.b[m];
  const Vec3 sh = shift[codes[m]];
  const Vec3 d{k.x[j] + sh.x - k.x[i], k.y[j] + sh.y - k.y[i], k.z[j] + sh.z - k.z[i]};
  const PairGeom g = pair_geom(k, i, j, sh, norm(d), d);
  const BondParams& p = b.params[m];
  const Vec3 rel_spin{k.wx[j] - k.wx[i], k.wy[j] - k.wy[i], k.wz[j] - k.wz[i]};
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
    store_zero(o);
    return true;
  }
  const Vec3 c = cross(g.n, l.fs);
  const Vec3 moment = l.twist * g.n + l.bend;
  store(o, l.fn * g.n + l.fs, -g.da * c - moment, -g.db * c + moment);
  return false;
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
  for (const auto& s : wall_slots) {
    double* wf = &wall_f[6 * static_cast<std::size_t>(s.particle)];
    std::fill(wf, wf + 6, 0.0);
  }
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
    double* wf = &wall_f[6 * i];
    wf[0] += f.x;
    wf[1] += f.y;
    wf[2] += f.z;
    wf[3] += t.x;
    wf[4] += t.y;
    wf[5] += t.z;
    st.force -= f;
    st.stiffness_sum += kn;
    ++st.contacts;
  }
}

void World::Impl::update_walls() {
  const double dt = settings.timestep;
  // Driven particles: their resultant (from everything but their own platen mates) loads the wall.
  for (std::uint32_t i : driven) {
    const auto w = static_cast<std::size_t>(p.driver[i]);
    Vec3 f{};
    for (std::uint32_t q = pair_start[i]; q < pair_start[i + 1]; ++q) {
      const std::uint32_t inc = pair_inc[q];
      const PairSlot& s = pairs[inc >> 1U];
      const std::uint32_t other = (inc & 1U) ? s.i : s.j;
      if (p.has(other, kFlagDriven) && p.driver[other] == p.driver[i]) continue;
      const PairOut& o = pair_out[inc >> 1U];
      const Vec3 fo{o.f[0], o.f[1], o.f[2]};
      if (dot(fo, fo) > 0.0) wall_states[w].stiffness_sum += s.kn;
      f += (inc & 1U) ? fo : -fo;
    }
    for (std::uint32_t q = bond_start[i]; q < bond_start[i + 1]; ++q) {
      const std::uint32_t inc = bond_inc[q];
      const std::size_t m = inc >> 1U;
      const std::uint32_t other = (inc & 1U) ? bonds.a[m] : bonds.b[m];
      if (p.has(other, kFlagDriven) && p.driver[other] == p.driver[i]) continue;
      const PairOut& o = bond_out[m];
      const Vec3 fo{o.f[0], o.f[1], o.f[2]};
      if (bonds.state[m] == BondFailureMode::kIntact) wall_states[w].stiffness_sum += bonds.params[m].kn * bonds.params[m].area;
      f += (inc & 1U) ? fo : -fo;
    }
    wall_states[w].force += f;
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
  if (thread_failed.size() < static_cast<std::size_t>(nt)) thread_failed.resize(static_cast<std::size_t>(nt));
  for (auto& v : thread_failed) v.clear();
  const Kin kin{p.x.data(),  p.y.data(),  p.z.data(),  p.vx.data(), p.vy.data(),
                p.vz.data(), p.wx.data(), p.wy.data(), p.wz.data(), p.radius.data()};
  const bool with_walls = !walls.empty();
  const double alpha = settings.local_damping;
  const Vec3 g = settings.gravity;
  const double half_skin2 = 0.25 * skin_used * skin_used;
  double maxd2 = 0.0;
  PairSlot* const ps = pairs.data();
  PairOut* const po = pair_out.data();
  PairOut* const bo = bond_out.data();

#pragma omp parallel num_threads(nt)
  {
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < np; ++k) contact_kernel(kin, shift, ps[k], po[k], dt);

    auto& failed = thread_failed[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (std::size_t m = 0; m < nb; ++m) {
      if (bond_kernel(kin, shift, bonds, bond_code, m, bo[m], dt)) failed.push_back(static_cast<std::uint32_t>(m));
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
      const double mi = p.mass[i];
      double f0 = p.ext_fx[i] + mi * g.x, f1 = p.ext_fy[i] + mi * g.y, f2 = p.ext_fz[i] + mi * g.z;
      double t0 = p.ext_tx[i], t1 = p.ext_ty[i], t2 = p.ext_tz[i];
      for (std::uint32_t q = pair_start[i], e = pair_start[i + 1]; q < e; ++q) {
        const std::uint32_t inc = pair_inc[q];
        const PairOut& o = po[inc >> 1U];
        if (inc & 1U) {
          f0 += o.f[0];
          f1 += o.f[1];
          f2 += o.f[2];
          t0 += o.tj[0];
          t1 += o.tj[1];
          t2 += o.tj[2];
        } else {
          f0 -= o.f[0];
          f1 -= o.f[1];
          f2 -= o.f[2];
          t0 += o.ti[0];
          t1 += o.ti[1];
          t2 += o.ti[2];
        }
      }
      for (std::uint32_t q = bond_start[i], e = bond_start[i + 1]; q < e; ++q) {
        const std::uint32_t inc = bond_inc[q];
        const PairOut& o = bo[inc >> 1U];
        if (inc & 1U) {
          f0 += o.f[0];
          f1 += o.f[1];
          f2 += o.f[2];
          t0 += o.tj[0];
          t1 += o.tj[1];
          t2 += o.tj[2];
        } else {
          f0 -= o.f[0];
          f1 -= o.f[1];
          f2 -= o.f[2];
          t0 += o.ti[0];
          t1 += o.ti[1];
          t2 += o.ti[2];
        }
      }
      if (with_walls) {
        const double* wf = &wall_f[6 * i];
        f0 += wf[0];
        f1 += wf[1];
        f2 += wf[2];
        t0 += wf[3];
        t1 += wf[4];
        t2 += wf[5];
      }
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
        const double im = dt / (mi * p.density_scale[i]);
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
