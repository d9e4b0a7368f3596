#pragma once
// Production estimate of a designed well (issue 18; DESIGN.md §10 "Production", "Conventional
// reference"): K at the pumped τ, τ_rec and τ*, the conventional pack at the same proppant mass, F_CD,
// folds of increase (design/production.hpp) and the channel-over-conventional ratio.
//
// Half-length: the well's half_length_m, else x_f = V / (2 h w0 a) (half_length_from_proppant) with V
// the well's proppant volume (taken as the pillars' volume), h its pay zone (fracture height = pay zone),
// w0 the initial aperture (the well's, else the table's pillar height h0) and a = τ/(1 + τ) the pillars'
// areal fraction (Eq. 5) at the reference τ (pumped for a channel well that gives it, else τ_rec).
// Conventional pack at the same proppant mass per fracture area m = c τ/(1 + τ) (reference τ):
//   from the table's conventional reference when it has one and it holds the point
//   (conventional_pack_from_table; schema 3, docs/formats.md), else
//   the analytical fallback: a uniform layer of porosity φ = the table's pillar porosity at the well's
//   σ and the reference τ, thickness w = m / (ρ_s (1 − φ)), K = k_p(φ) w with Kozeny–Carman (Eq. 6) at
//   the mesh's sieve d_ave; ρ_s = 2650 kg/m³ (the paper's Table 2 grain density).
// Ratio: J/J0 of the channel design at the reference τ over J/J0 of the conventional pack, same k, x_f,
// r_e, r_w.
#include <optional>
#include <string>
#include <vector>

#include "design/design.hpp"
#include "design/production_types.hpp"

namespace chanfrac::design {

/// The analytical conventional pack (header): uniform layer of areal mass m [kg/m²] and porosity φ of
/// grains d_ave [m] and density ρ_s. Throws std::invalid_argument for m ≤ 0, φ outside (0, 1), d ≤ 0.
ConventionalPack conventional_pack_analytical(double areal_mass_kg_m2, double porosity, double d_ave_m,
                                              double grain_density_kg_m3 = proppant_grain_density_kg_m3);

/// The conventional pack from the table's conventional reference (schema 3, docs/formats.md) at the
/// conditions and τ (areal mass c τ/(1 + τ)): φ and the layer thickness w interpolated on the conventional
/// grid, K_conv = model::conventional_conductivity(φ, w, sieve d_ave); where the query's cell has a
/// crushed (closed) layer node, K_conv itself interpolated with 0 there. std::nullopt with the reason in
/// `why_not` when the table has no conventional reference or it does not hold the point (outside its axes
/// without extrapolation, a hole in the stencil).
std::optional<ConventionalPack> conventional_pack_from_table(const surrogate::Surrogate& s,
                                                             const Conditions& c, double tau,
                                                             bool allow_extrapolation, std::string& why_not);

/// The estimate for a designed well, or std::nullopt with the reason in `why_not` (no permeability,
/// neither half-length nor proppant volume and pay zone, fracture too long for r_e).
std::optional<ProductionEstimate> estimate_production(const surrogate::Surrogate& s, const wells::Well& w,
                                                      const Result& r, const Options& o,
                                                      const DrainageAssumptions& d, std::string& why_not);

}  // namespace chanfrac::design
