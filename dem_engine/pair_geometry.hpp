// The small value every pair law reads (HOOMD's evaluator idea): the relative kinematics of two bodies
// at their contact point, and what a law returns (force on B, torques on A and B). Written in scalars on
// purpose: the pair loop inlines the laws, and Vec3 temporaries there cost register spills.
#pragma once

#include <cmath>

#include "dem_engine/lanes.hpp"
#include "dem_engine/vec3.hpp"

namespace chanfrac::dem {

/// Relative kinematics of a pair A–B at its contact point (on the centre line, in the middle of the
/// overlap or gap). SI. R = double for one pair, lanes::Vd for several at once (lanes.hpp).
template <class R>
struct PairGeomT {
  R nx, ny, nz;  ///< unit normal from A to B
  R overlap;     ///< δ = R_A + R_B − |x_B − x_A| [m] (negative = gap)
  R da, db;      ///< lever arms from the centres to the contact point [m]
  R vn;          ///< separation rate v_rel · n [m/s] (positive when separating)
  R tx, ty, tz;  ///< tangential relative velocity of B w.r.t. A at the contact point [m/s]
  R spin;        ///< ½ (ω_A + ω_B) · n [rad/s] (the contact plane's spin about n)
};
using PairGeom = PairGeomT<double>;

/// Force on B and torques on A and B of one interaction (−f acts on A).
struct PairForce {
  Vec3 f, ti, tj;
};

/// Kinematics of one sphere as the pair loop reads it (centre, radius, velocity, spin; padded to two
/// cache-friendly halves). SI.
struct SphereKin {
  double x, y, z, r, vx, vy, vz, pad0, wx, wy, wz, pad1;
};
/// The same for kLanes spheres, one per lane (the radius, velocity and spin sphere_pair_geom reads).
template <class R>
struct SphereKinT {
  R r, vx, vy, vz, wx, wy, wz;
};

/// Geometry of spheres A and B with separation d = x_B − x_A = (dx, dy, dz) (periodic image resolved),
/// r2 = |d|² > 0:
///   n = d/|d|, δ = R_A + R_B − |d|, d_A = R_A − δ/2, d_B = R_B − δ/2,
///   v_rel = v_B − v_A − (d_A ω_A + d_B ω_B) × n,  v_n = v_rel · n,  v_t = v_rel − v_n n,
///   spin = ½ (ω_A + ω_B) · n.
/// K = SphereKin (R = double) or SphereKinT<R>.
template <class K, class R>
[[gnu::always_inline]] inline PairGeomT<R> sphere_pair_geom(const K& a, const K& b, R r2, R dx, R dy, R dz) {
  PairGeomT<R> g;
  const R r = lanes::sqrt(r2);
  const R ri = 1.0 / r;
  g.nx = dx * ri;
  g.ny = dy * ri;
  g.nz = dz * ri;
  g.overlap = a.r + b.r - r;
  g.da = a.r - 0.5 * g.overlap;
  g.db = b.r - 0.5 * g.overlap;
  const R ax = g.da * a.wx + g.db * b.wx, ay = g.da * a.wy + g.db * b.wy, az = g.da * a.wz + g.db * b.wz;
  const R vx = b.vx - a.vx - (ay * g.nz - az * g.ny);
  const R vy = b.vy - a.vy - (az * g.nx - ax * g.nz);
  const R vz = b.vz - a.vz - (ax * g.ny - ay * g.nx);
  g.vn = vx * g.nx + vy * g.ny + vz * g.nz;
  g.tx = vx - g.vn * g.nx;
  g.ty = vy - g.vn * g.ny;
  g.tz = vz - g.vn * g.nz;
  g.spin = 0.5 * ((a.wx + b.wx) * g.nx + (a.wy + b.wy) * g.ny + (a.wz + b.wz) * g.nz);
  return g;
}

/// Geometry of a sphere B (centre distance `dist` from the plane, radius r, velocity v, spin w) against a
/// planar wall A with unit normal n towards the sphere and velocity vw:
///   δ = r − dist, d_A = 0, d_B = dist (the contact point is the foot of the centre on the plane),
///   v_rel = v − dist (ω × n) − v_w, v_n = v_rel · n, v_t = v_rel − v_n n, spin = ½ ω · n.
inline PairGeom wall_pair_geom(const Vec3& n, double dist, double r, const Vec3& v, const Vec3& w,
                               const Vec3& vw) {
  const Vec3 vrel = v - dist * cross(w, n) - vw;
  const double vn = dot(vrel, n);
  const Vec3 vt = vrel - vn * n;
  return {n.x, n.y, n.z, r - dist, 0.0, dist, vn, vt.x, vt.y, vt.z, 0.5 * dot(w, n)};
}

/// Rotates a stored in-plane vector h (shear spring or displacement, bond shear force, bond bending
/// moment) into the current contact plane of g: the normal part is projected out and |h| restored
/// (rotation of the old plane onto the new one, LAMMPS granular history rotation), then h is spun
/// about n by θ (PFC's rigid-body spin term, θ = spin · Δt) [rad]:
///   p = h − (h·n) n,  p ← p |h|/|p|,  h ← p + θ (n × p).
/// The result lies in the plane ⟂ n with |h| unchanged to first order in θ.
/// (h2 = 0: h stays as it is; p2 = 0: no rescaling; written as per-lane selects, lanes.hpp.)
template <class R>
[[gnu::always_inline]] inline void rotate_into_plane(R& hx, R& hy, R& hz, const PairGeomT<R>& g, R theta) {
  const R h2 = hx * hx + hy * hy + hz * hz;
  const auto zero = h2 == 0.0;
  if (lanes::all(zero)) return;
  const R hn = hx * g.nx + hy * g.ny + hz * g.nz;
  R px = hx - hn * g.nx, py = hy - hn * g.ny, pz = hz - hn * g.nz;
  const R p2 = px * px + py * py + pz * pz;
  const auto rescale = p2 > 0.0;
  const R f = lanes::select_lazy(
      rescale, [&] { return lanes::sqrt(h2 / p2); }, lanes::splat<R>(1.0));
  px = lanes::select(rescale, px * f, px);
  py = lanes::select(rescale, py * f, py);
  pz = lanes::select(rescale, pz * f, pz);
  hx = lanes::select(zero, hx, px + theta * (g.ny * pz - g.nz * py));
  hy = lanes::select(zero, hy, py + theta * (g.nz * px - g.nx * pz));
  hz = lanes::select(zero, hz, pz + theta * (g.nx * py - g.ny * px));
}

/// Force of a contact with normal magnitude fn and shear force (fx, fy, fz) on B acting at the contact
/// point: f = fn n + F_s on B, torques −d_A (n × F_s) on A and −d_B (n × F_s) on B.
/// Out: PairForce (R = double) or any struct with f, ti, tj of {x, y, z} in R.
template <class R, class Out>
[[gnu::always_inline]] inline void contact_point_force(const PairGeomT<R>& g, R fn, R fx, R fy, R fz,
                                                       Out& out) {
  const R cx = g.ny * fz - g.nz * fy, cy = g.nz * fx - g.nx * fz, cz = g.nx * fy - g.ny * fx;
  out.f = {fn * g.nx + fx, fn * g.ny + fy, fn * g.nz + fz};
  out.ti = {-g.da * cx, -g.da * cy, -g.da * cz};
  out.tj = {-g.db * cx, -g.db * cy, -g.db * cz};
}

}  // namespace chanfrac::dem
