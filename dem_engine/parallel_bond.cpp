// Parallel-bond parameters from the materials (the bond law itself is inline in parallel_bond.hpp).
#include "dem_engine/parallel_bond.hpp"

#include <algorithm>
#include <numbers>

namespace chanfrac::dem {

BondParams make_bond_params(const Material& a, double radius_a, const Material& b, double radius_b) {
  const double lambda = std::min(a.bond_radius_multiplier, b.bond_radius_multiplier);
  const double rbar = lambda * std::min(radius_a, radius_b);
  const double d = radius_a + radius_b;
  const double e = 0.5 * (a.bond_modulus + b.bond_modulus);
  const double fn = 0.5 * (a.bond_kn_factor + b.bond_kn_factor);
  const double fs = 0.5 * (a.bond_ks_factor + b.bond_ks_factor);
  BondParams p;
  p.radius = rbar;
  p.area = std::numbers::pi * rbar * rbar;
  p.inertia = 0.25 * std::numbers::pi * rbar * rbar * rbar * rbar;
  p.polar = 2.0 * p.inertia;
  p.kn = fn * e / d;
  p.ks = fs * e / d;
  p.tensile_strength = std::min(a.bond_tensile_strength, b.bond_tensile_strength);
  p.shear_strength = std::min(a.bond_shear_strength, b.bond_shear_strength);
  return p;
}

}  // namespace chanfrac::dem
