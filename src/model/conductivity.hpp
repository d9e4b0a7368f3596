#pragma once
// Analytical conductivity model of channel fracturing (paper §2, Eqs. 5–13; DESIGN.md §4).
// Pure functions, SI units throughout: lengths in m, permeabilities in m², conductivity in m³.
// Conversions to the paper's and the field's units live in model/units.hpp.

namespace chanfrac::model {

/// Largest admissible time ratio: r/l → 1/2 in Eq. 5 gives τ → π/(4 − π) ≈ 3.6598.
inline constexpr double tau_max = 3.14159265358979323846 / (4.0 - 3.14159265358979323846);

/// Eq. 5: τ = π(r/l)² / (1 − π(r/l)²). Throws std::invalid_argument unless 0 < r/l < 1/2.
double tau_from_r_over_l(double r_over_l);

/// Inverse of Eq. 5: r/l = √(τ / (π(1 + τ))). Throws std::invalid_argument unless 0 < τ < tau_max.
double r_over_l_from_tau(double tau);

/// Eq. 6 (Kozeny–Carman, pillar): k_p = d_ave² φ³ / (180 (1 − φ)²) [m²].
/// d_ave_m > 0, porosity in (0, 1); throws std::invalid_argument otherwise.
double pillar_permeability(double d_ave_m, double porosity);

/// Eq. 7 (parallel plates, channel): k_f = w_f² / 12 [m²]. aperture_m > 0.
double channel_permeability(double aperture_m);

/// Eqs. 8–11: permeability of the quarter unit cell, pillar in series with channel strip by strip,
///   k_0 = ∫₀^r 2 k_p k_f / (k_p l + 2 (k_f − k_p) √(r² − y²)) dy + k_f (1 − 2r/l)   [m²],
/// evaluated in the y-form by GSL adaptive quadrature (QAGS, 1e-12 relative on k_0) after y = r sin θ,
/// which makes the integrand analytic (plain y has a square-root cusp at y = r):
///   k_0 / k_f = 2 (r/l) ∫₀^{π/2} κ cos θ / (κ + 2 (1 − κ)(r/l) cos θ) dθ + 1 − 2 r/l,   κ = k_p/k_f.
/// Depends on r/l only. k_p = k_f returns k_f and k_p = 0 returns k_f (1 − 2 r/l) exactly.
/// k_p ≥ 0, k_f > 0, 0 < r/l < 1/2; throws std::invalid_argument otherwise.
double fracture_permeability(double k_p, double k_f, double r_over_l);

/// Eq. 12: K = k_0 w_f [m³].
double conductivity(double k_0, double aperture_m);

/// Conventional reference (DESIGN.md §10): a uniform proppant layer of porosity φ and aperture w (no
/// channels) conducts K_conv = k_p(φ) w [m³], k_p by Eq. 6 (Kozeny–Carman, pillar_permeability) with the
/// mesh's d_ave. Throws std::invalid_argument unless d_ave > 0, 0 < φ < 1 and w > 0.
double conventional_conductivity(double porosity, double aperture_m, double d_ave_m);

/// Eq. 13: λ = E / σ (both in Pa).
double lambda_ratio(double E_Pa, double sigma_Pa);

/// Everything Eqs. 6, 7, 11, 12 give for one state of the fracture.
struct Conductivity {
  double k_p;  ///< pillar permeability [m²]
  double k_f;  ///< channel permeability [m²]
  double k_0;  ///< fracture (unit-cell) permeability [m²]
  double K;    ///< conductivity k_0 w_f [m³]
};

/// Eqs. 6, 7, 11, 12 chained: porosity φ and channel aperture w_f from the DEM, d_ave of the mesh.
Conductivity evaluate(double porosity, double aperture_m, double d_ave_m, double r_over_l);

}  // namespace chanfrac::model
