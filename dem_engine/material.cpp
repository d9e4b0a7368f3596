#include "dem_engine/material.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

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
  if (m.contact_model == ContactModel::kLinear) {
    require(fin(m.contact_modulus) && m.contact_modulus > 0.0, m, "contact_modulus", m.contact_modulus,
            "(0, inf) Pa");
  } else {
    require(fin(m.contact_modulus) && m.contact_modulus >= 0.0, m, "contact_modulus", m.contact_modulus,
            "[0, inf) Pa");
  }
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
  if (m.contact_model == ContactModel::kHertzMindlin) {
    require(fin(m.youngs_modulus) && m.youngs_modulus > 0.0, m, "youngs_modulus", m.youngs_modulus,
            "(0, inf) Pa (contact_model = hertz-mindlin)");
    require(fin(m.poisson_ratio) && m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5, m, "poisson_ratio",
            m.poisson_ratio, "(-1, 0.5) (contact_model = hertz-mindlin)");
  }
}

void validate_materials(const std::vector<Material>& set) {
  for (const auto& m : set) validate(m);
  for (const auto& h : set) {
    if (h.contact_model != ContactModel::kHertzMindlin || h.contact_modulus > 0.0) continue;
    for (const auto& o : set) {
      if (o.contact_model == ContactModel::kLinear) {
        throw std::invalid_argument("material '" + h.name +
                                    "' (contact_model = hertz-mindlin) meets material '" + o.name +
                                    "' (linear): their contacts are linear, so contact_modulus must be in "
                                    "(0, inf) Pa (got 0)");
      }
    }
  }
}

const char* contact_model_name(ContactModel m) {
  return m == ContactModel::kHertzMindlin ? "hertz-mindlin" : "linear";
}

double effective_mass(double m_a, double m_b) {
  if (std::isinf(m_a) && std::isinf(m_b)) return 0.0;
  if (std::isinf(m_a)) return m_b;
  if (std::isinf(m_b)) return m_a;
  return m_a * m_b / (m_a + m_b);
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

Material with_contact_modulus(Material m, double contact_modulus) {
  if (contact_modulus > 0.0) {
    const double f = contact_modulus / m.contact_modulus;
    m.contact_modulus = contact_modulus;
    m.bond_modulus *= f;
  }
  return m;
}

}  // namespace chanfrac::dem
