#pragma once
// Independent oracle for Eq. 11: the strip integral in closed form (derived here, not from the code).
//
// In dimensional form, with a = k_p l and b = 2 (k_f − k_p) r,
//   ∫₀^r 2 k_p k_f dy / (k_p l + 2 (k_f − k_p) √(r² − y²))
//     = 2 k_p k_f r C(a, b),   C(a, b) = ∫₀^{π/2} cos θ dθ / (a + b cos θ)      (y = r sin θ).
// Since cos θ / (a + b cos θ) = (1/b) [1 − a / (a + b cos θ)],
//   C = (1/b) [π/2 − a J],   J = ∫₀^{π/2} dθ / (a + b cos θ) = ∫₀¹ 2 dt / ((a + b) + (a − b) t²)   (t = tan
//   θ/2).
// With β = b/a (a > 0; a + b > 0 always for 0 < r/l < 1/2, so β > −1):
//   |β| < 1:  a J = arccos β / √(1 − β²)        (arctan form, tan(φ/2) = √((1 − β)/(1 + β)), cos φ = β)
//   β > 1:    a J = arccosh β / √(β² − 1)       (artanh form)
//   β = 1:    a J = 1.
// So C = (1/a) G(β) with G(β) = (π/2 − F(β)) / β, F(β) = a J. For small |β| G loses digits to
// cancellation; there its Taylor series is used: G = 1 − πβ/4 + 2β²/3 − 3πβ³/16 + 8β⁴/15 − 5πβ⁵/32 + ….
// Near β = 1, F(1 − e) = 1 + e/3 + 2e²/15 + 2e³/35 + … (analytic through β = 1).
#include <cmath>
#include <numbers>

namespace chanfrac::test {

/// F(β) = a J from the arccos / arccosh formulas (any β > −1, β ≠ 1).
inline double F_formula(double beta) {
  if (beta < 1.0) return std::acos(beta) / std::sqrt((1.0 - beta) * (1.0 + beta));
  return std::acosh(beta) / std::sqrt((beta - 1.0) * (beta + 1.0));
}

/// F near β = 1 from its Taylor series in e = 1 − β.
inline double F_series(double beta) {
  const double e = 1.0 - beta;
  return 1.0 + e / 3.0 + 2.0 * e * e / 15.0 + 2.0 * e * e * e / 35.0;
}

inline double F_closed(double beta) { return std::abs(1.0 - beta) < 1e-5 ? F_series(beta) : F_formula(beta); }

inline double G_formula(double beta) { return (std::numbers::pi / 2.0 - F_closed(beta)) / beta; }

/// G near β = 0 from its Taylor series.
inline double G_series(double b) {
  constexpr double pi = std::numbers::pi;
  return 1.0 - pi * b / 4.0 + 2.0 * b * b / 3.0 - 3.0 * pi * b * b * b / 16.0 + 8.0 * b * b * b * b / 15.0 -
         5.0 * pi * b * b * b * b * b / 32.0;
}

inline double G_closed(double beta) { return std::abs(beta) < 1e-3 ? G_series(beta) : G_formula(beta); }

/// k_0 of Eq. 11 in closed form, in dimensional variables (r and l separately) [m²].
inline double k0_closed(double k_p, double k_f, double r, double l) {
  const double tail = k_f * (1.0 - 2.0 * r / l);
  if (k_p == 0.0) return tail;
  const double a = k_p * l;
  const double b = 2.0 * (k_f - k_p) * r;
  const double C = G_closed(b / a) / a;
  return 2.0 * k_p * k_f * r * C + tail;
}

}  // namespace chanfrac::test
