#pragma once
// The values of a well's production estimate (design/well_production.hpp has the method); apart so that
// design::Result can carry them.
#include <string>
#include <vector>

#include "design/production.hpp"

namespace chanfrac::design {

inline constexpr double proppant_grain_density_kg_m3 = 2650.0;

/// One conductivity put through the production model.
struct ProductionPoint {
  std::string label;  ///< "pumped", "recommended", "tau*", "conventional"
  double tau = 0.0;   ///< τ of the channel design whose proppant mass it carries
  double K_m3 = 0.0;
  double fcd = 0.0;
  EffectiveRadius rw{};
  double folds = 0.0;  ///< J/J0
};

struct ConventionalPack {
  double areal_mass_kg_m2 = 0.0;  ///< c τ/(1 + τ)
  double porosity = 0.0;
  double thickness_m = 0.0;
  double K_m3 = 0.0;
  bool from_table = false;  ///< false: the analytical fallback (header)
  /// Why the fallback was used (the table has no conventional reference, the query lies outside it, ...),
  /// or, from the table, an extrapolation or closed-layer note; empty otherwise.
  std::string note;
};

struct ProductionEstimate {
  double permeability_m2 = 0.0;
  double half_length_m = 0.0;
  std::string half_length_basis;  ///< "given" or the estimate with its assumptions
  DrainageAssumptions drainage;
  double reference_tau = 0.0;
  std::vector<ProductionPoint> channel;  ///< pumped (if any), recommended, tau*
  ConventionalPack conventional;
  ProductionPoint conventional_point;
  double ratio = 0.0;  ///< J_channel(reference τ) / J_conventional

  /// The channel point at the reference τ (the one the ratio uses); nullptr if there is none.
  const ProductionPoint* reference() const {
    for (const auto& p : channel)
      if (p.tau == reference_tau) return &p;
    return channel.empty() ? nullptr : &channel.front();
  }
};

}  // namespace chanfrac::design
