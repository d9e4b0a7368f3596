// Small builders shared by the dem_engine tests.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "dem_engine/world.hpp"

namespace chanfrac::dem::test {

/// A material with round numbers: E_c = 1e8 Pa, k_particle = 2 D E_c, bond k̄ = E_c / D.
inline Material simple_material(double friction = 0.5, double strength = 1e30) {
  Material m;
  m.name = "test";
  m.density = 2650.0;
  m.contact_modulus = 1e8;
  m.kn_factor = 2.0;
  m.ks_factor = 2.0;
  m.friction = friction;
  m.bond_modulus = 1e8;
  m.bond_kn_factor = 1.0;
  m.bond_ks_factor = 1.0;
  m.bond_tensile_strength = strength;
  m.bond_shear_strength = strength;
  m.bond_radius_multiplier = 1.0;
  return m;
}

/// Settings for an undamped test in an unbounded box.
inline WorldSettings free_settings(double dt) {
  WorldSettings s;
  s.timestep = dt;
  s.local_damping = 0.0;
  return s;
}

}  // namespace chanfrac::dem::test
