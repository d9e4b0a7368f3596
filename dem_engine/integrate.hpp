// Internal to dem_engine (step.cpp): the leapfrog update of one particle with Cundall's local damping
// (World's class comment states the scheme; α = WorldSettings::local_damping).
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "dem_engine/world_impl.hpp"

namespace chanfrac::dem::kernel {

/// sgn(v) ∈ {+1.0, −1.0, +0.0} (+0.0 also for ±0 and NaN), branch-free: the damping term's sign may change
/// every step, so a branch would mispredict. With SSE2 (every x86-64) two compare masks select ±1
/// (fewer instructions than the int difference converted to a double, and the leapfrog calls sgn six
/// times per particle-step); the values, and so every product with them, are the same bits.
[[gnu::always_inline]] inline double sgn(double v) {
#if defined(__SSE2__)
  const __m128d x = _mm_set_sd(v), zero = _mm_setzero_pd();
  const __m128d pos = _mm_and_pd(_mm_cmplt_sd(zero, x), _mm_set_sd(1.0));
  const __m128d neg = _mm_and_pd(_mm_cmplt_sd(x, zero), _mm_set_sd(-1.0));
  return _mm_cvtsd_f64(_mm_or_pd(pos, neg));
#else
  return static_cast<double>((v > 0.0) - (v < 0.0));
#endif
}

/// One component's damped velocity update, v + (f − α |f| sgn(v)) m: the scalar formula of the leapfrog.
[[gnu::always_inline]] inline double damp_one(double v, double f, double alpha, double m) {
  return v + (f - alpha * std::abs(f) * sgn(v)) * m;
}

#if defined(__SSE2__)
/// damp_one() for two components at once (lane 0 and lane 1): the same IEEE operations in the same order in
/// each lane (|f| by clearing the sign bit, as std::abs; sgn by the same two compare masks), so each lane is
/// bitwise damp_one() of its own inputs, in half the instructions (the leapfrog damps six components).
[[gnu::always_inline]] inline __m128d damped2(__m128d v, __m128d f, __m128d alpha, __m128d m) {
  const __m128d zero = _mm_setzero_pd();
  const __m128d sg = _mm_or_pd(_mm_and_pd(_mm_cmplt_pd(zero, v), _mm_set1_pd(1.0)),
                               _mm_and_pd(_mm_cmplt_pd(v, zero), _mm_set1_pd(-1.0)));
  const __m128d absf = _mm_andnot_pd(_mm_set1_pd(-0.0), f);
  return _mm_add_pd(v, _mm_mul_pd(_mm_sub_pd(f, _mm_mul_pd(_mm_mul_pd(alpha, absf), sg)), m));
}
#endif

/// The six damped components of one particle (translation with m = Δt/m̃, rotation with Δt/Ĩ), in place.
[[gnu::always_inline]] inline void damp_all(double (&v)[6], const double (&f)[6], double alpha, double im,
                                            double ii) {
#if defined(__SSE2__)
  const __m128d a = _mm_set1_pd(alpha);
  const __m128d r0 = damped2(_mm_set_pd(v[1], v[0]), _mm_set_pd(f[1], f[0]), a, _mm_set1_pd(im));
  const __m128d r1 = damped2(_mm_set_pd(v[3], v[2]), _mm_set_pd(f[3], f[2]), a, _mm_set_pd(ii, im));
  const __m128d r2 = damped2(_mm_set_pd(v[5], v[4]), _mm_set_pd(f[5], f[4]), a, _mm_set1_pd(ii));
  v[0] = _mm_cvtsd_f64(r0);
  v[1] = _mm_cvtsd_f64(_mm_unpackhi_pd(r0, r0));
  v[2] = _mm_cvtsd_f64(r1);
  v[3] = _mm_cvtsd_f64(_mm_unpackhi_pd(r1, r1));
  v[4] = _mm_cvtsd_f64(r2);
  v[5] = _mm_cvtsd_f64(_mm_unpackhi_pd(r2, r2));
#else
  for (int k = 0; k < 6; ++k) v[k] = damp_one(v[k], f[k], alpha, k < 3 ? im : ii);
#endif
}

/// Raw pointers to the particle arrays (ParticleState's vectors) for the per-particle loops.
struct ParticlePtrs {
  double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *fx, *fy, *fz, *tx, *ty, *tz;
  const double *ext_fx, *ext_fy, *ext_fz, *ext_tx, *ext_ty, *ext_tz, *radius, *mass, *inertia, *density_scale;
  const double *rx, *ry, *rz;
  const std::uint8_t* flags;
  const std::int32_t* driver;
};

/// Start of a step for particle i: its kinematics packed into kn[i] (the pair loops' AoS copy) and its
/// accumulator set to the external load plus gravity m g.
[[gnu::always_inline]] inline void pack_one(const ParticlePtrs P, KinRec* kn, Acc* ac, const Vec3& g,
                                            std::size_t i) {
  kn[i] = KinRec{P.x[i],  P.y[i], P.z[i],  P.radius[i], P.vx[i], P.vy[i],
                 P.vz[i], 0.0,    P.wx[i], P.wy[i],     P.wz[i], 0.0};
  const double mi = P.mass[i];
  ac[i] = Acc{{P.ext_fx[i] + mi * g.x, P.ext_fy[i] + mi * g.y, P.ext_fz[i] + mi * g.z},
              {P.ext_tx[i], P.ext_ty[i], P.ext_tz[i]}};
}

/// pack_one() for particles i and i + 1: two particles' values read per SSE2 load from the SoA arrays and
/// transposed into the two records (m g per lane, the same products and sums), so kn and ac get the same
/// bits.
[[gnu::always_inline]] inline void pack_two(const ParticlePtrs P, KinRec* kn, Acc* ac, const Vec3& g,
                                            std::size_t i) {
#if defined(__SSE2__)
  // Pairs (u, v) of fields adjacent in a record: (u_i, v_i) to record i, (u_{i+1}, v_{i+1}) to record i + 1.
  const auto put = [](double* a, double* b, __m128d u, __m128d v) {
    _mm_storeu_pd(a, _mm_unpacklo_pd(u, v));
    _mm_storeu_pd(b, _mm_unpackhi_pd(u, v));
  };
  const auto ld = [i](const double* p) { return _mm_loadu_pd(p + i); };
  KinRec& ka = kn[i];
  KinRec& kb = kn[i + 1];
  put(&ka.x, &kb.x, ld(P.x), ld(P.y));
  put(&ka.z, &kb.z, ld(P.z), ld(P.radius));
  put(&ka.vx, &kb.vx, ld(P.vx), ld(P.vy));
  put(&ka.vz, &kb.vz, ld(P.vz), _mm_setzero_pd());
  put(&ka.wx, &kb.wx, ld(P.wx), ld(P.wy));
  put(&ka.wz, &kb.wz, ld(P.wz), _mm_setzero_pd());
  const __m128d m = ld(P.mass);
  const __m128d fx = _mm_add_pd(ld(P.ext_fx), _mm_mul_pd(m, _mm_set1_pd(g.x)));
  const __m128d fy = _mm_add_pd(ld(P.ext_fy), _mm_mul_pd(m, _mm_set1_pd(g.y)));
  const __m128d fz = _mm_add_pd(ld(P.ext_fz), _mm_mul_pd(m, _mm_set1_pd(g.z)));
  put(&ac[i].f[0], &ac[i + 1].f[0], fx, fy);
  put(&ac[i].f[2], &ac[i + 1].f[2], fz, ld(P.ext_tx));
  put(&ac[i].t[1], &ac[i + 1].t[1], ld(P.ext_ty), ld(P.ext_tz));
#else
  pack_one(P, kn, ac, g, i);
  pack_one(P, kn, ac, g, i + 1);
#endif
}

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
    if (damped) {  // vx += (f0 − α |f0| sgn(vx)) Δt/m̃, ... (damp_one(), two components at a time)
      double v[6] = {vx, vy, vz, wx, wy, wz};
      damp_all(v, {f0, f1, f2, t0, t1, t2}, alpha, im, ii);
      vx = v[0];
      vy = v[1];
      vz = v[2];
      wx = v[3];
      wy = v[4];
      wz = v[5];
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

/// integrate_one() for particles i and i + 1 at once, one per SSE2 lane: the same IEEE operations in the
/// same order in each lane (damped2 for the damping), so every stored number and both drifts are bitwise
/// those of integrate_one(i) and integrate_one(i + 1); the SoA arrays are read and written two particles per
/// instruction (about half the instructions of two calls). A pair with a fixed or driven particle runs as
/// two integrate_one() calls. d0, d1: the squared drifts of i and i + 1.
[[gnu::always_inline]] inline void integrate_two(const ParticlePtrs P, const Acc* ac, const Wall* walls,
                                                 double dt, double alpha, bool damped, std::size_t i,
                                                 double& d0, double& d1) {
#if defined(__SSE2__)
  if (((P.flags[i] | P.flags[i + 1]) & (kFlagFixed | kFlagDriven)) == 0) {
    const Acc& a = ac[i];
    const Acc& b = ac[i + 1];
    const __m128d f0 = _mm_set_pd(b.f[0], a.f[0]), f1 = _mm_set_pd(b.f[1], a.f[1]),
                  f2 = _mm_set_pd(b.f[2], a.f[2]), t0 = _mm_set_pd(b.t[0], a.t[0]),
                  t1 = _mm_set_pd(b.t[1], a.t[1]), t2 = _mm_set_pd(b.t[2], a.t[2]);
    _mm_storeu_pd(P.fx + i, f0);
    _mm_storeu_pd(P.fy + i, f1);
    _mm_storeu_pd(P.fz + i, f2);
    _mm_storeu_pd(P.tx + i, t0);
    _mm_storeu_pd(P.ty + i, t1);
    _mm_storeu_pd(P.tz + i, t2);
    const __m128d h = _mm_set1_pd(dt), ds = _mm_loadu_pd(P.density_scale + i);
    const __m128d im = _mm_div_pd(h, _mm_mul_pd(_mm_loadu_pd(P.mass + i), ds));
    const __m128d ii = _mm_div_pd(h, _mm_mul_pd(_mm_loadu_pd(P.inertia + i), ds));
    __m128d vx = _mm_loadu_pd(P.vx + i), vy = _mm_loadu_pd(P.vy + i), vz = _mm_loadu_pd(P.vz + i);
    __m128d wx = _mm_loadu_pd(P.wx + i), wy = _mm_loadu_pd(P.wy + i), wz = _mm_loadu_pd(P.wz + i);
    if (damped) {
      const __m128d al = _mm_set1_pd(alpha);
      vx = damped2(vx, f0, al, im);
      vy = damped2(vy, f1, al, im);
      vz = damped2(vz, f2, al, im);
      wx = damped2(wx, t0, al, ii);
      wy = damped2(wy, t1, al, ii);
      wz = damped2(wz, t2, al, ii);
    } else {
      vx = _mm_add_pd(vx, _mm_mul_pd(f0, im));
      vy = _mm_add_pd(vy, _mm_mul_pd(f1, im));
      vz = _mm_add_pd(vz, _mm_mul_pd(f2, im));
      wx = _mm_add_pd(wx, _mm_mul_pd(t0, ii));
      wy = _mm_add_pd(wy, _mm_mul_pd(t1, ii));
      wz = _mm_add_pd(wz, _mm_mul_pd(t2, ii));
    }
    _mm_storeu_pd(P.wx + i, wx);
    _mm_storeu_pd(P.wy + i, wy);
    _mm_storeu_pd(P.wz + i, wz);
    _mm_storeu_pd(P.vx + i, vx);
    _mm_storeu_pd(P.vy + i, vy);
    _mm_storeu_pd(P.vz + i, vz);
    const __m128d x = _mm_add_pd(_mm_loadu_pd(P.x + i), _mm_mul_pd(vx, h));
    const __m128d y = _mm_add_pd(_mm_loadu_pd(P.y + i), _mm_mul_pd(vy, h));
    const __m128d z = _mm_add_pd(_mm_loadu_pd(P.z + i), _mm_mul_pd(vz, h));
    _mm_storeu_pd(P.x + i, x);
    _mm_storeu_pd(P.y + i, y);
    _mm_storeu_pd(P.z + i, z);
    const __m128d ddx = _mm_sub_pd(x, _mm_loadu_pd(P.rx + i)), ddy = _mm_sub_pd(y, _mm_loadu_pd(P.ry + i)),
                  ddz = _mm_sub_pd(z, _mm_loadu_pd(P.rz + i));
    const __m128d d2 =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(ddx, ddx), _mm_mul_pd(ddy, ddy)), _mm_mul_pd(ddz, ddz));
    d0 = _mm_cvtsd_f64(d2);
    d1 = _mm_cvtsd_f64(_mm_unpackhi_pd(d2, d2));
    return;
  }
#endif
  d0 = integrate_one(P, ac, walls, dt, alpha, damped, i);
  d1 = integrate_one(P, ac, walls, dt, alpha, damped, i + 1);
}

}  // namespace chanfrac::dem::kernel
