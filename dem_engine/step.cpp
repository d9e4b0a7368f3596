// One explicit time step.
//  1. pack the kinematics into an AoS copy and initialise the per-particle accumulators (parallel);
//  2. contact + bond kernels per pair, block by block (WorldSettings::parallel_blocks): pairs inside a
//     block add straight into the accumulators, pairs across blocks and loose bonds write per-pair slots
//     that each particle gathers afterwards in index order; the summation order is fixed by the blocks,
//     not by the threads, so the trajectories are bitwise identical for any thread count;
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

/// Relative kinematics of a pair at its contact point (centre line, middle of the overlap or gap),
/// written out in scalars (the pair loops are the hot path; Vec3 temporaries cost register spills).
struct PairGeom {
  double nx, ny, nz;  ///< unit normal from A to B
  double overlap;
  double da, db;      ///< lever arms from the centres to the contact point
  double vn;          ///< separation rate (v_rel · n)
  double tx, ty, tz;  ///< tangential relative velocity of B w.r.t. A at the contact point
  double spin;        ///< ½ (ω_A + ω_B) · n
};

[[gnu::always_inline]] inline PairGeom pair_geom(const KinRec& a, const KinRec& b, double r2, double dx,
                                                 double dy, double dz) {
  PairGeom g;
  const double r = std::sqrt(r2);
  const double ri = 1.0 / r;
  g.nx = dx * ri;
  g.ny = dy * ri;
  g.nz = dz * ri;
  g.overlap = a.r + b.r - r;
  g.da = a.r - 0.5 * g.overlap;
  g.db = b.r - 0.5 * g.overlap;
  // v_rel = v_B − v_A − (d_A ω_A + d_B ω_B) × n
  const double ax = g.da * a.wx + g.db * b.wx, ay = g.da * a.wy + g.db * b.wy, az = g.da * a.wz + g.db * b.wz;
  const double vx = b.vx - a.vx - (ay * g.nz - az * g.ny);
  const double vy = b.vy - a.vy - (az * g.nx - ax * g.nz);
  const double vz = b.vz - a.vz - (ax * g.ny - ay * g.nx);
  g.vn = vx * g.nx + vy * g.ny + vz * g.nz;
  g.tx = vx - g.vn * g.nx;
  g.ty = vy - g.vn * g.ny;
  g.tz = vz - g.vn * g.nz;
  g.spin = 0.5 * ((a.wx + b.wx) * g.nx + (a.wy + b.wy) * g.ny + (a.wz + b.wz) * g.nz);
  return g;
}

/// rotate_into_plane (contact_law.hpp) on scalars: project out the normal part, restore |h|, spin by θ.
[[gnu::always_inline]] inline void rotate_in_place(double& hx, double& hy, double& hz, const PairGeom& g,
                                                   double theta) {
  const double h2 = hx * hx + hy * hy + hz * hz;
  if (h2 == 0.0) return;
  const double hn = hx * g.nx + hy * g.ny + hz * g.nz;
  double px = hx - hn * g.nx, py = hy - hn * g.ny, pz = hz - hn * g.nz;
  const double p2 = px * px + py * py + pz * pz;
  if (p2 > 0.0) {
    const double f = std::sqrt(h2 / p2);
    px *= f;
    py *= f;
    pz *= f;
  }
  hx = px + theta * (g.ny * pz - g.nz * py);
  hy = py + theta * (g.nz * px - g.nx * pz);
  hz = pz + theta * (g.nx * py - g.ny * px);
}

/// Separation vector B − A of a pair with periodic image code `code` (13 = no image).
[[gnu::always_inline]] inline void separation(const KinRec& a, const KinRec& b, const Vec3* shift,
                                              std::uint32_t code, double& dx, double& dy, double& dz) {
  if (code == 13) {
    dx = b.x - a.x;
    dy = b.y - a.y;
    dz = b.z - a.z;
  } else {
    const Vec3& sh = shift[code];
    dx = b.x + sh.x - a.x;
    dy = b.y + sh.y - a.y;
    dz = b.z + sh.z - a.z;
  }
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

/// Linear contact law on a pair's geometry (contact_law.hpp: contact_normal_force, contact_shear_update, the
/// same operations in scalars); updates the shear history in the slot.
[[gnu::always_inline]] inline void contact_law(const PairGeom g, PairSlot& s, PairResult& out, double dt) {
  const double fn = contact_normal_force(s.kn, g.overlap, s.damp_n, g.vn);
  // Shear spring: rotate into the current plane, increment by −k_s v_t dt, cap total (spring + dashpot).
  double hx = s.hx, hy = s.hy, hz = s.hz;
  rotate_in_place(hx, hy, hz, g, g.spin * dt);
  const double ksdt = s.ks * dt;
  hx -= ksdt * g.tx;
  hy -= ksdt * g.ty;
  hz -= ksdt * g.tz;
  double fx = hx - s.damp_t * g.tx, fy = hy - s.damp_t * g.ty, fz = hz - s.damp_t * g.tz;
  const double t2 = fx * fx + fy * fy + fz * fz;
  const double mu_fn = s.mu * fn;
  if (t2 > mu_fn * mu_fn) {
    const double c = t2 > 0.0 ? mu_fn / std::sqrt(t2) : 0.0;
    fx *= c;
    fy *= c;
    fz *= c;
    hx = fx + s.damp_t * g.tx;
    hy = fy + s.damp_t * g.ty;
    hz = fz + s.damp_t * g.tz;
  }
  s.hx = hx;
  s.hy = hy;
  s.hz = hz;
  // c = n × F_s; torques −d_A c on A and −d_B c on B.
  const double cx = g.ny * fz - g.nz * fy, cy = g.nz * fx - g.nx * fz, cz = g.nx * fy - g.ny * fx;
  out.f = {fn * g.nx + fx, fn * g.ny + fy, fn * g.nz + fz};
  out.ti = {-g.da * cx, -g.da * cy, -g.da * cz};
  out.tj = {-g.db * cx, -g.db * cy, -g.db * cz};
}

/// Not touching: the shear history is reset (only written when set, to keep the line clean).
[[gnu::always_inline]] inline void reset_history(PairSlot& s) {
  if (s.hx != 0.0 || s.hy != 0.0 || s.hz != 0.0) s.hx = s.hy = s.hz = 0.0;
}

/// Linear contact of one neighbour pair without a bond. Returns false if the pair does not touch.
[[gnu::always_inline]] inline bool contact_kernel(const KinRec* kin, const Vec3* shift, PairSlot& s,
                                                  PairResult& out, double dt) {
  const KinRec& a = kin[s.i];
  const KinRec& b = kin[s.j];
  double dx, dy, dz;
  separation(a, b, shift, s.code, dx, dy, dz);
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double rs = a.r + b.r;
  if (r2 >= rs * rs) {
    reset_history(s);
    return false;
  }
  contact_law(pair_geom(a, b, r2, dx, dy, dz), s, out, dt);
  return true;
}

/// bond_failure(p, bond_peak_stress(p, l)) without square roots: σ̄ ≥ σ̄_c ⇔ |M̄_b| R̄/I ≥ σ̄_c + F̄_n/A,
/// τ̄ ≥ τ̄_c ⇔ |F̄_s| ≥ A (τ̄_c − |M̄_t| R̄/J), each side compared squared when it is positive.
[[gnu::always_inline]] inline BondFailureMode bond_failure_fast(const BondParams& p, const BondLoad& l) {
  const double rhs_t = p.tensile_strength + l.fn / p.area;
  const double rb = p.radius / p.inertia;
  if (rhs_t <= 0.0 || dot(l.bend, l.bend) * (rb * rb) >= rhs_t * rhs_t) return BondFailureMode::kTension;
  const double rhs_s = p.area * (p.shear_strength - std::abs(l.twist) * p.radius / p.polar);
  if (rhs_s <= 0.0 || dot(l.fs, l.fs) >= rhs_s * rhs_s) return BondFailureMode::kShear;
  return BondFailureMode::kIntact;
}

/// Raw pointers to the bond arrays (so that stores into one array do not force reloads of the others'
/// vector bookkeeping).
struct BondPtrs {
  const std::uint32_t* a;
  const std::uint32_t* b;
  BondFailureMode* state;
  double *fn, *fsx, *fsy, *fsz, *twist, *bendx, *bendy, *bendz;
  const BondParams* params;
  const std::uint8_t* code;
  explicit BondPtrs(BondArrays& x, const std::uint8_t* codes)
      : a(x.a.data()),
        b(x.b.data()),
        state(x.state.data()),
        fn(x.fn.data()),
        fsx(x.fsx.data()),
        fsy(x.fsy.data()),
        fsz(x.fsz.data()),
        twist(x.twist.data()),
        bendx(x.bendx.data()),
        bendy(x.bendy.data()),
        bendz(x.bendz.data()),
        params(x.params.data()),
        code(codes) {}
};

/// Parallel bond law on a pair's geometry (parallel_bond.hpp: bond_load_update, the same operations in
/// scalars). Returns true if the bond still acts (out set), false if it broke in this step (state set).
[[gnu::always_inline]] inline bool bond_law(const PairGeom g, const KinRec& ka, const KinRec& kb,
                                            const BondPtrs& b, std::size_t m, PairResult& out, double dt) {
  const BondParams& p = b.params[m];
  const double theta = g.spin * dt;
  BondLoad l;
  // ΔF̄_n = k̄_n A ΔU_n with ΔU_n = −v_n dt; ΔF̄_s = −k̄_s A v_t dt.
  l.fn = b.fn[m] - p.kn * p.area * g.vn * dt;
  double sx = b.fsx[m], sy = b.fsy[m], sz = b.fsz[m];
  rotate_in_place(sx, sy, sz, g, theta);
  const double ksa = p.ks * p.area * dt;
  l.fs = {sx - ksa * g.tx, sy - ksa * g.ty, sz - ksa * g.tz};
  // Δθ = (ω_B − ω_A) dt split into twist (along n) and bending (in the plane).
  const double wx = kb.wx - ka.wx, wy = kb.wy - ka.wy, wz = kb.wz - ka.wz;
  const double wn = wx * g.nx + wy * g.ny + wz * g.nz;
  l.twist = b.twist[m] - p.ks * p.polar * wn * dt;
  double mx = b.bendx[m], my = b.bendy[m], mz = b.bendz[m];
  rotate_in_place(mx, my, mz, g, theta);
  const double kni = p.kn * p.inertia * dt;
  l.bend = {mx - kni * (wx - wn * g.nx), my - kni * (wy - wn * g.ny), mz - kni * (wz - wn * g.nz)};
  b.fn[m] = l.fn;
  b.fsx[m] = l.fs.x;
  b.fsy[m] = l.fs.y;
  b.fsz[m] = l.fs.z;
  b.twist[m] = l.twist;
  b.bendx[m] = l.bend.x;
  b.bendy[m] = l.bend.y;
  b.bendz[m] = l.bend.z;
  const BondFailureMode mode = bond_failure_fast(p, l);
  if (mode != BondFailureMode::kIntact) {
    b.state[m] = mode;
    return false;
  }
  const double cx = g.ny * l.fs.z - g.nz * l.fs.y, cy = g.nz * l.fs.x - g.nx * l.fs.z,
               cz = g.nx * l.fs.y - g.ny * l.fs.x;
  const double mox = l.twist * g.nx + l.bend.x, moy = l.twist * g.ny + l.bend.y,
               moz = l.twist * g.nz + l.bend.z;
  out.f = {l.fn * g.nx + l.fs.x, l.fn * g.ny + l.fs.y, l.fn * g.nz + l.fs.z};
  out.ti = {-g.da * cx - mox, -g.da * cy - moy, -g.da * cz - moz};
  out.tj = {-g.db * cx + mox, -g.db * cy + moy, -g.db * cz + moz};
  return true;
}

/// A bond that has no slot in the neighbour list (its ends are farther apart than the list's reach).
/// Returns 0 if broken before, 1 if it acts, 2 if it broke now.
[[gnu::always_inline]] inline int bond_kernel(const KinRec* kin, const Vec3* shift, const BondPtrs& b,
                                              std::size_t m, PairResult& out, double dt) {
  if (b.state[m] != BondFailureMode::kIntact) return 0;
  const KinRec& ka = kin[b.a[m]];
  const KinRec& kb = kin[b.b[m]];
  double dx, dy, dz;
  separation(ka, kb, shift, b.code[m], dx, dy, dz);
  const PairGeom g = pair_geom(ka, kb, dx * dx + dy * dy + dz * dz, dx, dy, dz);
  return bond_law(g, ka, kb, b, m, out, dt) ? 1 : 2;
}

/// One neighbour pair with everything it carries: the contact and, if the pair is bonded (bond index
/// `m` fused into the slot at the last build), the bond, from one geometry. Contact and bond are summed
/// into `out` (contact first); the separate forces go to fc / fb for the measurements. Returns the touch
/// bits; a bond that broke now is appended to `failed`.
[[gnu::always_inline]] inline std::uint8_t pair_kernel(const KinRec* kin, const Vec3* shift, PairSlot& s,
                                                       const BondPtrs& b, std::uint32_t m, PairResult& out,
                                                       Vec3* fc, Vec3* fb, double dt,
                                                       std::vector<std::uint32_t>& failed) {
  if (m == kNoBond || b.state[m] != BondFailureMode::kIntact) {
    if (!contact_kernel(kin, shift, s, out, dt)) return 0;
    *fc = out.f;
    return kTouchContact;
  }
  const KinRec& ka = kin[s.i];
  const KinRec& kb = kin[s.j];
  double dx, dy, dz;
  separation(ka, kb, shift, s.code, dx, dy, dz);
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double rs = ka.r + kb.r;
  const PairGeom g = pair_geom(ka, kb, r2, dx, dy, dz);
  std::uint8_t bits = 0;
  if (r2 < rs * rs) {
    contact_law(g, s, out, dt);
    *fc = out.f;
    bits = kTouchContact;
  } else {
    reset_history(s);
  }
  PairResult rb;
  if (bond_law(g, ka, kb, b, m, rb, dt)) {
    fb[m] = rb.f;
    if (bits) {
      out.f += rb.f;
      out.ti += rb.ti;
      out.tj += rb.tj;
    } else {
      out = rb;
    }
    bits |= kTouchBond;
  } else {
    failed.push_back(m);
  }
  return bits;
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

/// Forces of block b's pairs [k0, k1): a pair whose j is inside the block (j < hi) adds its force straight
/// into the accumulators, in pair order; a pair that crosses into a later block stores it in po[k] for the
/// gather. A separate function with everything passed by value, so that the array bases live in registers
/// (inside the OpenMP region they are shared and would be reloaded after every store).
/// kBonds = false: the block has no fused bond (the contact-only kernel, fewer live registers).
template <bool kBonds>
[[gnu::noinline, gnu::optimize("no-tree-slp-vectorize")]] void block_forces(
    const KinRec* kn, const Vec3* sh, PairSlot* ps, const std::uint32_t* pb, std::size_t k0, std::size_t k1,
    std::uint32_t hi, std::uint8_t* tc, Vec3* pf, PairOut* po, Acc* ac, const BondPtrs bp, Vec3* bf,
    double dt, std::vector<std::uint32_t>& failed) {
  PairResult r;
  for (std::size_t k = k0; k < k1; ++k) {
    std::uint8_t bits = 0;
    if constexpr (kBonds) {
      bits = pair_kernel(kn, sh, ps[k], bp, pb[k], r, pf + k, bf, dt, failed);
    } else {
      if (contact_kernel(kn, sh, ps[k], r, dt)) {
        pf[k] = r.f;
        bits = kTouchContact;
      }
    }
    tc[k] = bits;
    if (!bits) continue;
    if (ps[k].j < hi) {
      accumulate(ac, ps[k].i, ps[k].j, r);
    } else {
      store(po[k], r);
    }
  }
}

/// Raw pointers to the particle arrays (ParticleState's vectors) for the per-particle loops.
struct ParticlePtrs {
  double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *fx, *fy, *fz, *tx, *ty, *tz;
  const double *ext_fx, *ext_fy, *ext_fz, *ext_tx, *ext_ty, *ext_tz, *radius, *mass, *inertia, *density_scale;
  const double *rx, *ry, *rz;
  const std::uint8_t* flags;
  const std::int32_t* driver;
};

/// Leapfrog update of particle i from its summed force/torque; returns its squared drift since the last
/// neighbour build. P is taken by value so that the compiler keeps the array bases in registers.
[[gnu::always_inline]] inline double integrate_one(const ParticlePtrs P, const Acc* ac, const Wall* walls,
                                                   double dt, double alpha, bool damped, std::size_t i) {
  const Acc& a = ac[i];
  const double f0 = a.f[0], f1 = a.f[1], f2 = a.f[2], t0 = a.t[0], t1 = a.t[1], t2 = a.t[2];
  P.fx[i] = f0;
  P.fy[i] = f1;
  P.fz[i] = f2;
  P.tx[i] = t0;
  P.ty[i] = t1;
  P.tz[i] = t2;
  const std::uint8_t fl = P.flags[i];
  if (fl & kFlagFixed) return 0.0;
  double vx = P.vx[i], vy = P.vy[i], vz = P.vz[i];
  if (fl & kFlagDriven) {
    const Vec3 v = walls[P.driver[i]].velocity;
    vx = v.x;
    vy = v.y;
    vz = v.z;
    P.wx[i] = P.wy[i] = P.wz[i] = 0.0;
  } else {
    const double im = dt / (P.mass[i] * P.density_scale[i]);
    const double ii = dt / (P.inertia[i] * P.density_scale[i]);
    double wx = P.wx[i], wy = P.wy[i], wz = P.wz[i];
    if (damped) {
      vx += (f0 - alpha * std::abs(f0) * sgn(vx)) * im;
      vy += (f1 - alpha * std::abs(f1) * sgn(vy)) * im;
      vz += (f2 - alpha * std::abs(f2) * sgn(vz)) * im;
      wx += (t0 - alpha * std::abs(t0) * sgn(wx)) * ii;
      wy += (t1 - alpha * std::abs(t1) * sgn(wy)) * ii;
      wz += (t2 - alpha * std::abs(t2) * sgn(wz)) * ii;
    } else {  // α = 0: the damping term is exactly zero
      vx += f0 * im;
      vy += f1 * im;
      vz += f2 * im;
      wx += t0 * ii;
      wy += t1 * ii;
      wz += t2 * ii;
    }
    P.wx[i] = wx;
    P.wy[i] = wy;
    P.wz[i] = wz;
  }
  P.vx[i] = vx;
  P.vy[i] = vy;
  P.vz[i] = vz;
  const double x = P.x[i] + vx * dt, y = P.y[i] + vy * dt, z = P.z[i] + vz * dt;
  P.x[i] = x;
  P.y[i] = y;
  P.z[i] = z;
  const double ddx = x - P.rx[i], ddy = y - P.ry[i], ddz = z - P.rz[i];
  return ddx * ddx + ddy * ddy + ddz * ddz;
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
    wall_states[w].force +=
        Vec3{a.f[0] - p.ext_fx[i] - p.mass[i] * g.x, a.f[1] - p.ext_fy[i] - p.mass[i] * g.y,
             a.f[2] - p.ext_fz[i] - p.mass[i] * g.z};
    for (std::uint32_t q = pair_start[i]; q < pair_start[i + 1]; ++q) {
      const std::uint32_t k = pair_inc[q] >> 1U;
      const PairSlot& s = pairs[k];
      const std::uint32_t other = (pair_inc[q] & 1U) ? s.i : s.j;
      if (p.has(other, kFlagDriven) && p.driver[other] == p.driver[i]) continue;
      if (touch[k] & kTouchContact) wall_states[w].stiffness_sum += s.kn;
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
  const int nt = threads();
  const std::uint32_t* const pb = pair_bond.data();
  const std::uint32_t* const lb = loose_bonds.data();
  const std::size_t nl = loose_bonds.size();
  const std::size_t nblk = block_pair.size() - 1;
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
  const BondPtrs bp(bonds, bond_code.data());
  const Vec3* const sh = shift.data();
  Vec3* const pf = pair_f.data();
  Vec3* const bf = bond_f.data();
  const bool damped = alpha != 0.0;
  // Raw pointers to the particle arrays: stores into one must not force reloads of the others' bases.
  const ParticlePtrs P{
      p.x.data(),      p.y.data(),      p.z.data(),      p.vx.data(),      p.vy.data(),
      p.vz.data(),     p.wx.data(),     p.wy.data(),     p.wz.data(),      p.fx.data(),
      p.fy.data(),     p.fz.data(),     p.tx.data(),     p.ty.data(),      p.tz.data(),
      p.ext_fx.data(), p.ext_fy.data(), p.ext_fz.data(), p.ext_tx.data(),  p.ext_ty.data(),
      p.ext_tz.data(), p.radius.data(), p.mass.data(),   p.inertia.data(), p.density_scale.data(),
      rx.data(),       ry.data(),       rz.data(),       p.flags.data(),   p.driver.data()};

  // Without walls nothing needs the complete force set between the gather and the update, so the two are
  // fused into one loop (one barrier less per step; barriers are what costs on a loaded machine).
  const bool has_walls = !walls.empty();

  // Every particle's forces are summed in one fixed order, whatever the number of threads: first its
  // block's internal pairs in pair order (block_forces), then its cross-block pairs in pair order, then
  // its loose bonds in bond order (gather). Hence 1 and N threads give bitwise-identical trajectories.
#pragma omp parallel num_threads(nt) reduction(max : maxd2)
  {
    // Thread-local copy of the array bases (the shared one's address escapes into the OpenMP data block,
    // so the compiler would reload the bases after every store).
    const ParticlePtrs Pl = P;
    const Wall* const wl = walls.data();
    const auto gather = [&](std::size_t i) {
      Acc a = ac[i];
      for (std::uint32_t q = cross_start[i], e = cross_start[i + 1]; q < e; ++q) {
        const std::uint32_t inc = cross_inc[q];
        if (tc[inc >> 1U]) add_out(a, po[inc >> 1U], (inc & 1U) != 0);
      }
      for (std::uint32_t q = loose_start[i], e = loose_start[i + 1]; q < e; ++q) {
        const std::uint32_t inc = loose_inc[q];
        if (bp.state[inc >> 1U] == BondFailureMode::kIntact) add_out(a, bo[inc >> 1U], (inc & 1U) != 0);
      }
      ac[i] = a;
    };
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      kn[i] = KinRec{Pl.x[i],  Pl.y[i], Pl.z[i],  Pl.radius[i], Pl.vx[i], Pl.vy[i],
                     Pl.vz[i], 0.0,     Pl.wx[i], Pl.wy[i],     Pl.wz[i], 0.0};
      const double mi = Pl.mass[i];
      ac[i] = Acc{{Pl.ext_fx[i] + mi * g.x, Pl.ext_fy[i] + mi * g.y, Pl.ext_fz[i] + mi * g.z},
                  {Pl.ext_tx[i], Pl.ext_ty[i], Pl.ext_tz[i]}};
    }

    auto& failed = thread_failed[static_cast<std::size_t>(omp_get_thread_num())];
    // A block's direct adds touch only its own particles, so blocks may go to any thread in any order;
    // static, so that a thread's blocks are the particle range its static loops below also own (cache).
#pragma omp for schedule(static) nowait
    for (std::size_t b = 0; b < nblk; ++b) {
      if (block_bonds[b]) {
        block_forces<true>(kn, sh, ps, pb, block_pair[b], block_pair[b + 1], block_lo[b + 1], tc, pf, po, ac,
                           bp, bf, dt, failed);
      } else {
        block_forces<false>(kn, sh, ps, pb, block_pair[b], block_pair[b + 1], block_lo[b + 1], tc, pf, po, ac,
                            bp, bf, dt, failed);
      }
    }
#pragma omp for schedule(static)
    for (std::size_t q = 0; q < nl; ++q) {
      PairResult r;
      const std::uint32_t m = lb[q];
      const int st = bond_kernel(kn, sh, bp, m, r, dt);
      if (st == 1) {
        bf[m] = r.f;
        store(bo[m], r);
      } else if (st == 2) {
        failed.push_back(m);
      }
    }
    if (has_walls) {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) gather(i);
#pragma omp single
      {
        wall_forces();
        update_walls();
      }
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        maxd2 = std::max(maxd2, integrate_one(Pl, ac, wl, dt, alpha, damped, i));
    } else {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        gather(i);
        maxd2 = std::max(maxd2, integrate_one(Pl, ac, wl, dt, alpha, damped, i));
      }
    }
  }

  // Failure log, in bond order (independent of the thread count). Positions from the packed copy of the
  // state at the start of the step, i.e. where the bond broke.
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
        const Vec3 xa{kin[a].x, kin[a].y, kin[a].z};
        const Vec3 d = Vec3{kin[b].x, kin[b].y, kin[b].z} + shift[bond_code[m]] - xa;
        const double r = norm(d);
        const double overlap = kin[a].r + kin[b].r - r;
        const Vec3 pos = xa + (kin[a].r - 0.5 * overlap) / r * d;
        const BondStress st = bond_peak_stress(bonds.params[m], bonds.load(m));
        failures.push_back({m, a, b, bonds.state[m], pos, time, steps, st.sigma, st.tau});
        if (bonds.state[m] == BondFailureMode::kTension) {
          ++tensile_failures;
        } else {
          ++shear_failures;
        }
      }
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
