// Internal to dem_engine (step.cpp): one neighbour pair or loose bond per call, from the packed
// kinematics to the force. The kernels only resolve the periodic image, build the pair geometry and call
// the laws of contact_law.hpp and parallel_bond.hpp; they hold no physics of their own.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/lanes.hpp"
#include "dem_engine/pair_geometry.hpp"
#include "dem_engine/parallel_bond.hpp"
#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem::kernel {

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

inline void store(PairOut& o, const PairForce& r) {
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

inline void accumulate(Acc* acc, std::uint32_t i, std::uint32_t j, const PairForce& r) {
  Acc& a = acc[i];
  Acc& b = acc[j];
  a.f[0] -= r.f.x;
  a.f[1] -= r.f.y;
  a.f[2] -= r.f.z;
  a.t[0] += r.ti.x;
  a.t[1] += r.ti.y;
  a.t[2] += r.ti.z;
  b.add(r.f, r.tj);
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

/// The slot's contact law on g. kHertz = false: the World has no Hertz–Mindlin pair, the linear law
/// without a model check.
template <bool kHertz>
[[gnu::always_inline]] inline void slot_contact(const PairGeom& g, PairSlot& s, PairForce& out, double dt) {
  if constexpr (kHertz) {
    contact_force(s.model, g, s.c, s.h, out, dt);
  } else {
    linear_contact(g, s.c, s.h, out, dt);
  }
}

/// Not touching: the shear history is reset (only written when set, to keep the line clean). "Set" is
/// h.x != 0 || h.y != 0 || h.z != 0, tested on the bit patterns: a double compares unequal to 0 exactly when
/// a bit other than the sign bit is set (±0 are equal to 0, a NaN is not), so one test of the three ORed
/// patterns shifted past the sign bit replaces three compares and branches (it runs for every pair that does
/// not touch).
[[gnu::always_inline]] inline void reset_history(PairSlot& s) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  if (((bits(s.h.x) | bits(s.h.y) | bits(s.h.z)) << 1U) != 0) s.h = {};
}

/// Contact of one neighbour pair without a bond. Returns false if the pair does not touch.
template <bool kHertz>
[[gnu::always_inline]] inline bool contact_kernel(const KinRec* kin, const Vec3* shift, PairSlot& s,
                                                  PairForce& out, double dt) {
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
  slot_contact<kHertz>(sphere_pair_geom(a, b, r2, dx, dy, dz), s, out, dt);
  return true;
}

#if defined(__AVX__)
/// kLanes consecutive neighbour pairs s[0, kLanes) without bonds, with the linear law, one pair per lane
/// (lanes.hpp): the kinematics and coefficients are gathered per pair, then sphere_pair_geom and
/// linear_contact run once for all lanes, so every pair gets bitwise the result contact_kernel<false>
/// gives it alone. Returns bit l set if pair l touches (out[l] its force, its history updated); a pair
/// that does not touch has its history reset, as in contact_kernel.
[[gnu::always_inline]] inline unsigned contact_lanes(const KinRec* kin, const Vec3* shift, PairSlot* s,
                                                     PairForce* out, double dt) {
  using lanes::Vd;
  constexpr int kL = lanes::kLanes;
  enum { kDx, kDy, kDz, kA, kB = kA + 7, kKn = kB + 7, kKs, kMu, kDampN, kDampT, kHx, kHy, kHz, kFields };
  alignas(64) double in[kFields][kL];
  for (int l = 0; l < kL; ++l) {
    const PairSlot& q = s[l];
    const KinRec& a = kin[q.i];
    const KinRec& b = kin[q.j];
    separation(a, b, shift, q.code, in[kDx][l], in[kDy][l], in[kDz][l]);
    const double ka[7] = {a.r, a.vx, a.vy, a.vz, a.wx, a.wy, a.wz},
                 kb[7] = {b.r, b.vx, b.vy, b.vz, b.wx, b.wy, b.wz};
    for (int f = 0; f < 7; ++f) {
      in[kA + f][l] = ka[f];
      in[kB + f][l] = kb[f];
    }
    const double c[5] = {q.c.kn, q.c.ks, q.c.mu, q.c.damp_n, q.c.damp_t}, h[3] = {q.h.x, q.h.y, q.h.z};
    for (int f = 0; f < 5; ++f) in[kKn + f][l] = c[f];
    for (int f = 0; f < 3; ++f) in[kHx + f][l] = h[f];
  }
  const auto v = [&](int f) { return lanes::load(in[f]); };
  const Vd dx = v(kDx), dy = v(kDy), dz = v(kDz);
  const SphereKinT<Vd> ka{v(kA), v(kA + 1), v(kA + 2), v(kA + 3), v(kA + 4), v(kA + 5), v(kA + 6)};
  const SphereKinT<Vd> kb{v(kB), v(kB + 1), v(kB + 2), v(kB + 3), v(kB + 4), v(kB + 5), v(kB + 6)};
  const Vd r2 = dx * dx + dy * dy + dz * dz;
  const Vd rs = ka.r + kb.r;
  const auto apart = r2 >= rs * rs;
  const ContactCoefficientsT<Vd> c{v(kKn), v(kKs), v(kMu), v(kDampN), v(kDampT)};
  Vd hx = v(kHx), hy = v(kHy), hz = v(kHz);
  struct V3 {
    Vd x, y, z;
  };
  struct {
    V3 f, ti, tj;
  } o;
  linear_contact(sphere_pair_geom(ka, kb, r2, dx, dy, dz), c, hx, hy, hz, o, dt);
  unsigned bits = 0;
  for (int l = 0; l < kL; ++l) {
    if (apart[l]) {
      reset_history(s[l]);
      continue;
    }
    bits |= 1U << l;
    s[l].h = {hx[l], hy[l], hz[l]};
    out[l].f = {o.f.x[l], o.f.y[l], o.f.z[l]};
    out[l].ti = {o.ti.x[l], o.ti.y[l], o.ti.z[l]};
    out[l].tj = {o.tj.x[l], o.tj.y[l], o.tj.z[l]};
  }
  return bits;
}
#endif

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

/// Bond m on the pair geometry g: bond_load_update, stored back, then bond_failure. Returns true if the
/// bond still acts (out = bond_force), false if it broke in this step (state set).
[[gnu::always_inline]] inline bool bond_step(const PairGeom g, const KinRec& ka, const KinRec& kb,
                                             const BondPtrs& b, std::size_t m, PairForce& out, double dt) {
  const BondParams& p = b.params[m];
  BondLoad l{b.fn[m], {b.fsx[m], b.fsy[m], b.fsz[m]}, b.twist[m], {b.bendx[m], b.bendy[m], b.bendz[m]}};
  bond_load_update(g, p, l, kb.wx - ka.wx, kb.wy - ka.wy, kb.wz - ka.wz, dt);
  b.fn[m] = l.fn;
  b.fsx[m] = l.fs.x;
  b.fsy[m] = l.fs.y;
  b.fsz[m] = l.fs.z;
  b.twist[m] = l.twist;
  b.bendx[m] = l.bend.x;
  b.bendy[m] = l.bend.y;
  b.bendz[m] = l.bend.z;
  const BondFailureMode mode = bond_failure(p, l);
  if (mode != BondFailureMode::kIntact) {
    b.state[m] = mode;
    return false;
  }
  bond_force(g, l, out);
  return true;
}

/// A bond that has no slot in the neighbour list (its ends are farther apart than the list's reach).
/// Returns 0 if broken before, 1 if it acts, 2 if it broke now.
[[gnu::always_inline]] inline int bond_kernel(const KinRec* kin, const Vec3* shift, const BondPtrs& b,
                                              std::size_t m, PairForce& out, double dt) {
  if (b.state[m] != BondFailureMode::kIntact) return 0;
  const KinRec& ka = kin[b.a[m]];
  const KinRec& kb = kin[b.b[m]];
  double dx, dy, dz;
  separation(ka, kb, shift, b.code[m], dx, dy, dz);
  const PairGeom g = sphere_pair_geom(ka, kb, dx * dx + dy * dy + dz * dz, dx, dy, dz);
  return bond_step(g, ka, kb, b, m, out, dt) ? 1 : 2;
}

/// One neighbour pair with everything it carries: the contact and, if the pair is bonded (bond index
/// `m` fused into the slot at the last build), the bond, from one geometry. Contact and bond are summed
/// into `out` (contact first); the separate forces go to fc / fb for the measurements. Returns the touch
/// bits; a bond that broke now is appended to `failed`.
template <bool kHertz>
[[gnu::always_inline]] inline std::uint8_t pair_kernel(const KinRec* kin, const Vec3* shift, PairSlot& s,
                                                       const BondPtrs& b, std::uint32_t m, PairForce& out,
                                                       Vec3* fc, Vec3* fb, double dt,
                                                       std::vector<std::uint32_t>& failed) {
  if (m == kNoBond || b.state[m] != BondFailureMode::kIntact) {
    if (!contact_kernel<kHertz>(kin, shift, s, out, dt)) return 0;
    *fc = out.f;
    return kTouchContact;
  }
  const KinRec& ka = kin[s.i];
  const KinRec& kb = kin[s.j];
  double dx, dy, dz;
  separation(ka, kb, shift, s.code, dx, dy, dz);
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double rs = ka.r + kb.r;
  const PairGeom g = sphere_pair_geom(ka, kb, r2, dx, dy, dz);
  std::uint8_t bits = 0;
  if (r2 < rs * rs) {
    slot_contact<kHertz>(g, s, out, dt);
    *fc = out.f;
    bits = kTouchContact;
  } else {
    reset_history(s);
  }
  PairForce rb;
  if (bond_step(g, ka, kb, b, m, rb, dt)) {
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

}  // namespace chanfrac::dem::kernel
