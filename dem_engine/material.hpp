// Micro-mechanical material parameters (paper Tables 1 and 2) and the laws that turn them into
// particle, contact and bond stiffnesses. Values are data (data/materials/*.mat), not code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace chanfrac::dem {

/// Contact law of a material (material-file key `contact_model`; the pair rule is pair_contact_model in
/// contact_law.hpp).
enum class ContactModel : std::uint8_t {
  kLinear = 0,       ///< "linear": the paper's linear law with the stiffnesses below (default)
  kHertzMindlin = 1  ///< "hertz-mindlin": Hertz normal, Mindlin no-slip tangential, from E and ν
};

/// One material of the bonded-particle model. All SI.
///
/// Particle stiffness from its own diameter D = 2R (paper Tables 1 and 2):
///   k_n,particle = kn_factor · D · E_c,   k_s,particle = ks_factor · D · E_c      [N/m]
/// (rock: ks_factor = 2, kn_factor = 2.6·2 = 5.2; proppant: kn_factor = ks_factor = 2).
/// Parallel-bond stiffness per area (Potyondy & Cundall 2004) from the pair's D = R_A + R_B:
///   k̄_n = bond_kn_factor · Ē_c / D,   k̄_s = bond_ks_factor · Ē_c / D                [Pa/m]
/// (rock: bond_ks_factor = 1, bond_kn_factor = 2.6; proppant: both 1).
struct Material {
  std::string name;
  double density = 2650.0;              ///< ρ [kg/m³]
  double contact_modulus = 0.0;         ///< E_c of the linear contact [Pa]
  double kn_factor = 2.0;               ///< k_n = kn_factor · D · E_c [-]
  double ks_factor = 2.0;               ///< k_s = ks_factor · D · E_c [-]
  double friction = 0.5;                ///< μ [-]
  double bond_modulus = 0.0;            ///< Ē_c of the parallel bond [Pa]
  double bond_kn_factor = 1.0;          ///< k̄_n = bond_kn_factor · Ē_c / D [-]
  double bond_ks_factor = 1.0;          ///< k̄_s = bond_ks_factor · Ē_c / D [-]
  double bond_tensile_strength = 0.0;   ///< σ̄_c [Pa]
  double bond_shear_strength = 0.0;     ///< τ̄_c [Pa]
  double bond_radius_multiplier = 1.0;  ///< λ̄ [-]
  ContactModel contact_model = ContactModel::kLinear;
  double youngs_modulus = 0.0;  ///< grain E [Pa] (Hertz–Mindlin only)
  double poisson_ratio = 0.0;   ///< grain ν [-] (Hertz–Mindlin only)
};

/// "linear" or "hertz-mindlin".
const char* contact_model_name(ContactModel m);

/// Throws std::invalid_argument naming the field, its value and the allowed range if a field is
/// out of range (density, moduli, factors > 0 where stiffness is needed, friction ≥ 0, strengths ≥ 0,
/// 0 < λ̄ ≤ 1; Hertz–Mindlin: E > 0, −1 < ν < 0.5; the contact modulus may then be 0, which only a
/// linear pair with another material would need, see validate_materials).
void validate(const Material& m);
/// validate() of each, plus: a Hertz–Mindlin material that meets a linear one in `set` (the pair is then
/// linear) needs contact_modulus > 0. Throws std::invalid_argument naming both materials.
void validate_materials(const std::vector<Material>& set);

/// `m` with its contact modulus E_c set to `contact_modulus` and the bond modulus Ē_c scaled by the
/// same factor (Table 1 ties both to one E_c, so a target E moves them together). Unchanged if
/// contact_modulus <= 0.
Material with_contact_modulus(Material m, double contact_modulus);

/// Mass of a sphere m = ρ (4/3) π R³ [kg].
double sphere_mass(double density, double radius);
/// Moment of inertia of a solid sphere I = (2/5) m R² [kg·m²].
double sphere_inertia(double mass, double radius);

/// Particle normal stiffness k_n = kn_factor · (2R) · E_c [N/m] (paper Tables 1–2).
double particle_normal_stiffness(const Material& m, double radius);
/// Particle shear stiffness k_s = ks_factor · (2R) · E_c [N/m] (paper Tables 1–2).
double particle_shear_stiffness(const Material& m, double radius);

/// Series combination of two springs k = k_A k_B / (k_A + k_B) [N/m] (PFC 4 linear contact).
/// An infinite k_B (rigid wall) gives k_A. Zero if either is zero.
double series_stiffness(double k_a, double k_b);

/// Contact friction of a pair: min(μ_A, μ_B) [-] (DESIGN.md §5).
double contact_friction(const Material& a, const Material& b);

/// Effective mass of a pair m* = m_A m_B/(m_A + m_B) [kg]; an infinite mass (fixed or driven body)
/// gives the other one, two infinite masses give 0 (no dashpot).
double effective_mass(double m_a, double m_b);

}  // namespace chanfrac::dem
