// Eq. 5 of the paper (DESIGN.md §4), once: the time ratio τ = t_p/t_f of a square cell of side l around
// a cylindrical pillar of radius r is the pillar's share of the cell area over the channel's,
//   τ = π (r/l)² / (1 − π (r/l)²),     inverse  r/l = √(τ / (π (1 + τ))),
// r/l ∈ (0, 1/2] ⇔ τ ∈ (0, τ_max], τ_max = π/(4 − π) ≈ 3.6598 (r/l = 1/2: the pillar touches its
// periodic images). At a fixed side l the same inverse gives the pillar radius (pillar_radius_from_side).
// Standard library only; inline, so the analytical model and the DEM scenario share it.
#pragma once

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace chanfrac::dem {

/// Largest τ of Eq. 5: r/l → 1/2 gives τ_max = π/(4 − π) [-].
inline constexpr double kTauMax = std::numbers::pi / (4.0 - std::numbers::pi);

namespace detail {
[[noreturn]] inline void eq5_reject(const char* name, double v, const char* range) {
  std::ostringstream s;
  s.precision(6);
  s << "Eq. 5: " << name << " = " << v << " must be in " << range;
  throw std::invalid_argument(s.str());
}
}  // namespace detail

/// Eq. 5: τ = π q² / (1 − π q²), q = r/l [-]. Throws std::invalid_argument unless 0 < q ≤ 1/2 (a relative
/// round-off of 2e-12 above 1/2 is admitted, e.g. a cell side of 2r computed from τ_max).
inline double tau_from_r_over_l(double r_over_l) {
  if (!(r_over_l > 0.0) || !(r_over_l <= 0.5 * (1.0 + 2e-12)))
    detail::eq5_reject("r/l", r_over_l, "(0, 0.5]");
  const double area_fraction = std::numbers::pi * r_over_l * r_over_l;  // pillar footprint / cell area
  return area_fraction / (1.0 - area_fraction);
}

/// Inverse of Eq. 5: r/l = √(τ / (π (1 + τ))), capped at 1/2 [-]. Throws std::invalid_argument unless
/// 0 < τ ≤ τ_max (a relative round-off of 1e-12 above τ_max is admitted).
inline double r_over_l_from_tau(double tau) {
  if (!(tau > 0.0) || tau > kTauMax * (1.0 + 1e-12))
    detail::eq5_reject("tau", tau, "(0, pi/(4 - pi) = 3.66]");
  const double q = std::sqrt(tau / (std::numbers::pi * (1.0 + tau)));
  return q < 0.5 ? q : 0.5;
}

/// The τ geometry at a fixed cell side (DESIGN.md §10, `cell.geometry = "fixed-side"`): the pillar radius
/// r = l √(τ / (π (1 + τ))) = l · r_over_l_from_tau(τ) [m] of a cell of side l [m]; the paper's §4.3
/// reading, l = 13.54 mm gives r ≈ 5 mm at τ = 0.75. Throws std::invalid_argument unless 0 < τ ≤ τ_max
/// and l > 0.
inline double pillar_radius_from_side(double tau, double cell_side) {
  if (!(cell_side > 0.0) || !std::isfinite(cell_side))
    detail::eq5_reject("cell side l [m]", cell_side, "(0, inf)");
  return cell_side * r_over_l_from_tau(tau);
}

}  // namespace chanfrac::dem
