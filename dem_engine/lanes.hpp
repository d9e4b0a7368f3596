// The arithmetic types the pair laws are written in (pair_geometry.hpp, contact_law.hpp): a plain double
// (one pair) or, in an AVX build (x86-64-v3, CMakePresets.json), a GCC vector of kLanes = 4 doubles (four
// pairs at once). Every operation on a vector is the same IEEE operation lane by lane (+, −,
// ×, ÷ and √ are correctly rounded in both), and a branch of the scalar law is a per-lane select of
// values computed either way, so a pair's result is bitwise the same in a lane as alone. Contraction of
// a·b + c into fused multiply-adds would break this; the build keeps it off (-ffp-contract=off,
// dem_engine/CMakeLists.txt).
#pragma once

#include <cmath>
#include <cstring>
#include <type_traits>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace chanfrac::dem::lanes {

// Only AVX builds run pairs in lanes: with the two lanes of SSE2 the gather of each pair's kinematics
// costs more than the halved arithmetic saves (docs/performance.md, issue 15 measurements).
#if defined(__AVX__)
inline constexpr int kLanes = 4;
#else
inline constexpr int kLanes = 1;
#endif

#if defined(__AVX__)
/// kLanes doubles, one per pair.
using Vd = double __attribute__((vector_size(8 * kLanes)));
#else
using Vd = double;
#endif

/// The value x in every lane.
template <class R>
[[gnu::always_inline]] inline R splat(double x) {
  if constexpr (std::is_same_v<R, double>) {
    return x;
  } else {
    return R{} + x;
  }
}

/// Per lane: m ? a : b (m a bool for a double, a lane mask from a vector comparison otherwise).
template <class M, class R>
[[gnu::always_inline]] inline R select(M m, R a, R b) {
  return m ? a : b;
}
/// True if m holds in every lane (for a bool: m), so a law can skip work no lane needs.
/// None: m holds in no lane.
[[gnu::always_inline]] inline bool all(bool m) { return m; }
[[gnu::always_inline]] inline bool none(bool m) { return !m; }
#if defined(__AVX__)
template <class M>
[[gnu::always_inline]] inline bool all(M m) {
  return _mm256_movemask_pd(reinterpret_cast<__m256d>(m)) == 0xF;
}
template <class M>
[[gnu::always_inline]] inline bool none(M m) {
  return _mm256_movemask_pd(reinterpret_cast<__m256d>(m)) == 0;
}
#endif
/// select(m, a(), b) where a() is costly (a square root, a division): a double evaluates a() only if m.
/// (A vector ?: evaluates both sides.)
template <class M, class R, class F>
[[gnu::always_inline]] inline R select_lazy(M m, F a, R b) {
  return m ? a() : b;
}

/// Correctly rounded square root, per lane.
[[gnu::always_inline]] inline double sqrt(double x) { return std::sqrt(x); }
#if defined(__AVX__)
[[gnu::always_inline]] inline Vd sqrt(Vd x) {
  return reinterpret_cast<Vd>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x)));
}
#endif

/// Loads kLanes consecutive doubles (no alignment required).
[[gnu::always_inline]] inline Vd load(const double* p) {
  Vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
/// Stores kLanes consecutive doubles.
[[gnu::always_inline]] inline void store(double* p, Vd v) { std::memcpy(p, &v, sizeof v); }

}  // namespace chanfrac::dem::lanes
