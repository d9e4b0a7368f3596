// Parallel bond of Potyondy & Cundall (2004), "A bonded-particle model for rock", IJRMMS 41:1329.
#pragma once

#include <cstdint>

#include "dem_engine/material.hpp"
#include "dem_engine/vec3.hpp"

namespace chanfrac::dem {

/// Geometry and stiffness of one parallel bond. SI.
///   R̄ = λ̄ min(R_A, R_B), A = π R̄², I = π R̄⁴/4, J = π R̄⁴/2                  (P&C 2004 eq. 4–5)
///   k̄_n, k̄_s per area [Pa/m] from Material (Ē_c / (R_A + R_B) times the table factors).
struct BondParams {
  double radius = 0.0;            ///< R̄ [m]
  double area = 0.0;              ///< A [m²]
  double inertia = 0.0;           ///< I [m⁴]
  double polar = 0.0;             ///< J [m⁴]
  double kn = 0.0;                ///< k̄_n [Pa/m]
  double ks = 0.0;                ///< k̄_s [Pa/m]
  double tensile_strength = 0.0;  ///< σ̄_c [Pa]
  double shear_strength = 0.0;    ///< τ̄_c [Pa]
};

/// Bond between particles of materials a and b (radii in m). For two different materials the moduli
/// and factors are averaged arithmetically and the strengths and λ̄ take the smaller value.
BondParams make_bond_params(const Material& a, double radius_a, const Material& b, double radius_b);

/// Force and moment carried by a bond, acting on particle B (the opposite acts on A).
///   fn > 0 compression (P&C sign), fs ⟂ n, twist = M̄ · n, bend ⟂ n.
struct BondLoad {
  double fn = 0.0;     ///< F̄_n [N]
  Vec3 fs{};           ///< F̄_s [N]
  double twist = 0.0;  ///< M̄_twist [N·m]
  Vec3 bend{};         ///< M̄_bend [N·m]
};

/// Peak stresses of a bond (P&C 2004 eq. 7): σ̄ = −F̄_n/A + |M̄_bend| R̄/I (tension positive),
/// τ̄ = |F̄_s|/A + |M̄_twist| R̄/J  [Pa].
struct BondStress {
  double sigma = 0.0;
  double tau = 0.0;
};
inline BondStress bond_peak_stress(const BondParams& p, const BondLoad& l) {
  return {-l.fn / p.area + norm(l.bend) * p.radius / p.inertia,
          norm(l.fs) / p.area + std::abs(l.twist) * p.radius / p.polar};
}

enum class BondFailureMode : std::uint8_t { kIntact = 0, kTension = 1, kShear = 2 };

/// Failure test of P&C 2004: tension if σ̄ ≥ σ̄_c, else shear if τ̄ ≥ τ̄_c, else intact.
inline BondFailureMode bond_failure(const BondParams& p, const BondStress& s) {
  if (s.sigma >= p.tensile_strength) return BondFailureMode::kTension;
  if (s.tau >= p.shear_strength) return BondFailureMode::kShear;
  return BondFailureMode::kIntact;
}

/// Incremental update of a bond load for one step (P&C 2004 eq. 6), stored vectors first rotated
/// into the current plane (rotate_into_plane with the same spin angle as the contact):
///   ΔF̄_n = k̄_n A ΔU_n,  ΔF̄_s = −k̄_s A ΔU_s,  ΔM̄_twist = −k̄_s J Δθ_n,  ΔM̄_bend = −k̄_n I Δθ_s
/// with ΔU_n = −(v_rel·n) dt (approach positive), ΔU_s = v_t dt, Δθ = (ω_B − ω_A) dt split into
/// Δθ_n = (Δθ·n) and Δθ_s = Δθ − Δθ_n n. v_rel is B's velocity relative to A at the contact point.
BondLoad bond_load_update(const BondParams& p, const BondLoad& old, const Vec3& n, double spin_angle,
                          double vn, const Vec3& vt, const Vec3& rel_spin, double dt);

}  // namespace chanfrac::dem
