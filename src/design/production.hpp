#pragma once
// Production uplift of a propped fracture (DESIGN.md §10 "Production"): dimensionless fracture
// conductivity, the pseudo-radial effective wellbore radius and the folds of increase over the
// unfractured well at pseudo-steady state. SI throughout (conductivity K in m³ = m²·m).
//
//   F_CD = K / (k x_f)                                                     (Cinco-Ley & Samaniego 1981)
//   r_w' = x_f e^{−f(F_CD)},  f(u) = (1.65 − 0.328u + 0.116u²) / (1 + 0.18u + 0.064u² + 0.005u³),
//          u = ln F_CD — the fit of the Cinco-Ley & Samaniego curve in Economides, Oligney & Valkó,
//          *Unified Fracture Design* (2002), used for 0.1 ≤ F_CD ≤ 1000;
//   F_CD < 0.1:   r_w' = 0.2807 K / k  (= 0.2807 F_CD x_f; low-conductivity limit);
//   F_CD > 1000:  r_w' = x_f / 2       (Prats 1961, infinite conductivity).
//   J/J0 = (ln(r_e/r_w) − 0.75) / (ln(r_e/r_w') − 0.75)   (pseudo-steady state, circular drainage area).
// The fit meets its limits within 8 % at F_CD = 0.1 (0.0304 vs 0.0281 x_f) and 2 % at 1000
// (0.493 vs 0.5 x_f). DESIGN.md §10 prints the cubic coefficient as 0.05; 0.005 is the published value
// (only it reproduces both limits; tests/design/test_production.cpp checks them).

namespace chanfrac::design {

/// Which form gave r_w'.
enum class RadiusRegime {
  kLowConductivity,  ///< F_CD < 0.1: r_w' = 0.2807 F_CD x_f
  kCincoLeyFit,      ///< 0.1 ≤ F_CD ≤ 1000: the fit
  kInfinite,         ///< F_CD > 1000: r_w' = x_f / 2
};

struct EffectiveRadius {
  double radius = 0.0;  ///< r_w' [m]
  RadiusRegime regime = RadiusRegime::kCincoLeyFit;
};

/// Drainage geometry of the folds-of-increase estimate (stated assumptions, user-settable).
struct DrainageAssumptions {
  double drainage_radius = 400.0;  ///< r_e [m] (≈ 50 ha drainage area)
  double wellbore_radius = 0.1;    ///< r_w [m] (≈ 7 7/8 in hole)
};

/// F_CD = K / (k x_f) [-]. K [m³], k [m²], x_f [m]; each > 0 and finite, else std::invalid_argument.
double dimensionless_conductivity(double conductivity, double permeability, double half_length);

/// The Cinco-Ley & Samaniego fit f(F_CD) = ln(x_f / r_w') [-] for 0.1 ≤ F_CD ≤ 1000
/// (std::invalid_argument outside).
double cinco_ley_f(double fcd);

/// Pseudo-radial effective wellbore radius of a vertical fracture of half-length x_f and F_CD (header).
EffectiveRadius effective_wellbore_radius(double fcd, double half_length);

/// Folds of increase J/J0 of a well whose effective radius is r_w' (header); below 1 when r_w' < r_w.
/// Throws std::invalid_argument unless r_e > r_w > 0 and ln(r_e/r_w') > 0.75 (the fracture must stay
/// well inside the drainage area for the pseudo-radial picture to hold; the message names r_w', r_e).
double folds_of_increase(double effective_radius, const DrainageAssumptions& a = {});

/// Half-length from the pumped proppant: two wings of height h over which proppant of bulk volume V
/// fills a layer of thickness w over the areal fraction a of the fracture (a = τ/(1 + τ) for channel
/// fracturing with pillars of height w, Eq. 5; 1 for a uniform layer): x_f = V / (2 h w a) [m].
double half_length_from_proppant(double proppant_bulk_volume, double fracture_height, double layer_thickness,
                                 double areal_fraction);

/// Initial reservoir pore pressure from depth and the pressure coefficient (equivalent density):
/// p = ρ_eq g z [Pa], ρ_eq [kg/m³] (1.48 g/cm³ = 1480 kg/m³), z true vertical depth [m], g = 9.80665 m/s².
double initial_pore_pressure(double depth, double pressure_coefficient);

/// Effective closure stress on the proppant, σ_eff = σ_hmin − p_wf [Pa] (DESIGN.md §10), p_wf the
/// bottom-hole flowing pressure. Throws std::invalid_argument unless 0 ≤ p_wf < σ_hmin (the message
/// names both: a well flowing above its closure stress holds its fracture open hydraulically).
double effective_closure_stress(double min_horizontal_stress, double flowing_pressure);

}  // namespace chanfrac::design
