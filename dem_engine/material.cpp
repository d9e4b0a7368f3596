#include "dem_engine/material.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/parallel_bond.hpp"

namespace chanfrac::dem {
namespace {

void require(bool ok, const Material& m, const char* field, double value, const char* range) {
  if (!ok) {
    throw std::invalid_argument("material '" + m.name + "': " + field + " = " + std::to_string(value) +
                                " is outside the allowed range " + range);
  }
}

}  // namespace

void validate(const Material& m) {
  const auto fin = [](double v) { return std::isfinite(v); };
  require(fin(m.density) && m.density > 0.0, m, "density", m.density, "(0, inf) kg/m^3");
  require(fin(m.contact_modulus) && m.contact_modulus > 0.0, m, "contact_modulus", m.contact_modulus,
          "(0, inf) Pa");
  require(fin(m.kn_factor) && m.kn_factor > 0.0, m, "kn_factor", m.kn_factor, "(0, inf)");
  require(fin(m.ks_factor) && m.ks_factor >= 0.0, m, "ks_factor", m.ks_factor, "[0, inf)");
  require(fin(m.friction) && m.friction >= 0.0, m, "friction", m.friction, "[0, inf)");
  require(fin(m.bond_modulus) && m.bond_modulus >= 0.0, m, "bond_modulus", m.bond_modulus, "[0, inf) Pa");
  require(fin(m.bond_kn_factor) && m.bond_kn_factor >= 0.0, m, "bond_kn_factor", m.bond_kn_factor,
          "[0, inf)");
  require(fin(m.bond_ks_factor) && m.bond_ks_factor >= 0.0, m, "bond_ks_factor", m.bond_ks_factor,
          "[0, inf)");
  require(m.bond_tensile_strength >= 0.0, m, "bond_tensile_strength", m.bond_tensile_strength, "[0, inf] Pa");
  require(m.bond_shear_strength >= 0.0, m, "bond_shear_strength", m.bond_shear_strength, "[0, inf] Pa");
  require(m.bond_radius_multiplier > 0.0 && m.bond_radius_multiplier <= 1.0, m, "bond_radius_multiplier",
          m.bond_radius_multiplier, "(0, 1]");
}

double sphere_mass(double density, double radius) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

double sphere_inertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

double particle_normal_stiffness(const Material& m, double radius) {
  return m.kn_factor * 2.0 * radius * m.contact_modulus;
}

double particle_shear_stiffness(const Material& m, double radius) {
  return m.ks_factor * 2.0 * radius * m.contact_modulus;
}

double series_stiffness(double k_a, double k_b) {
  if (k_a <= 0.0 || k_b <= 0.0) return 0.0;
  if (std::isinf(k_b)) return k_a;
  if (std::isinf(k_a)) return k_b;
  return k_a * k_b / (k_a + k_b);
}

double contact_friction(const Material& a, const Material& b) { return std::min(a.friction, b.friction); }

ContactParams make_contact_params(const Material& a, double radius_a, const Material& b, double radius_b) {
  return {series_stiffness(particle_normal_stiffness(a, radius_a), particle_normal_stiffness(b, radius_b)),
          series_stiffness(particle_shear_stiffness(a, radius_a), particle_shear_stiffness(b, radius_b)),
          contact_friction(a, b)};
}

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

BondLoad bond_load_update(const BondParams& p, const BondLoad& old, const Vec3& n, double spin_angle,
                          double vn, const Vec3& vt, const Vec3& rel_spin, double dt) {
  BondLoad l;
  l.fn = old.fn - p.kn * p.area * vn * dt;
  l.fs = rotate_into_plane(old.fs, n, spin_angle) - (p.ks * p.area * dt) * vt;
  const double wn = dot(rel_spin, n);
  l.twist = old.twist - p.ks * p.polar * wn * dt;
  l.bend = rotate_into_plane(old.bend, n, spin_angle) - (p.kn * p.inertia * dt) * (rel_spin - wn * n);
  return l;
}

Material with_contact_modulus(Material m, double contact_modulus) {
  if (contact_modulus > 0.0) {
    const double f = contact_modulus / m.contact_modulus;
    m.contact_modulus = contact_modulus;
    m.bond_modulus *= f;
  }
  return m;
}

}  // namespace chanfrac::dem
