// Parallel bond of Potyondy & Cundall (2004), "A bonded-particle model for rock", IJRMMS 41:1329.
#pragma once

#include <cmath>
#include <cstdint>

#include "dem_engine/material.hpp"
#include "dem_engine/pair_geometry.hpp"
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

/// Failure test of P&C 2004: tension if σ̄ ≥ σ̄_c, else shear if τ̄ ≥ τ̄_c, else intact, with σ̄, τ̄ of
/// bond_peak_stress, decided without square roots: σ̄ ≥ σ̄_c ⇔ |M̄_b| R̄/I ≥ σ̄_c + F̄_n/A and
/// τ̄ ≥ τ̄_c ⇔ |F̄_s| ≥ A (τ̄_c − |M̄_t| R̄/J), each side compared squared when it is positive.
[[gnu::always_inline]] inline BondFailureMode bond_failure(const BondParams& p, const BondLoad& l) {
  const double rhs_t = p.tensile_strength + l.fn / p.area;
  const double rb = p.radius / p.inertia;
  if (rhs_t <= 0.0 || dot(l.bend, l.bend) * (rb * rb) >= rhs_t * rhs_t) return BondFailureMode::kTension;
  const double rhs_s = p.area * (p.shear_strength - std::abs(l.twist) * p.radius / p.polar);
  if (rhs_s <= 0.0 || dot(l.fs, l.fs) >= rhs_s * rhs_s) return BondFailureMode::kShear;
  return BondFailureMode::kIntact;
}

/// Incremental update of a bond load for one step (P&C 2004 eq. 6), the stored vectors first rotated
/// into the current plane of g (rotate_into_plane with the contact's spin angle θ = spin Δt):
///   ΔF̄_n = k̄_n A ΔU_n,  ΔF̄_s = −k̄_s A ΔU_s,  ΔM̄_twist = −k̄_s J Δθ_n,  ΔM̄_bend = −k̄_n I Δθ_s
/// with ΔU_n = −v_n Δt (approach positive), ΔU_s = v_t Δt, Δθ = (ω_B − ω_A) Δt = w Δt split into
/// Δθ_n = Δθ·n and Δθ_s = Δθ − Δθ_n n. `w` = (wx, wy, wz) = ω_B − ω_A [rad/s]. Updates l in place.
[[gnu::always_inline]] inline void bond_load_update(const PairGeom& g, const BondParams& p, BondLoad& l,
                                                    double wx, double wy, double wz, double dt) {
  const double theta = g.spin * dt;
  l.fn = l.fn - p.kn * p.area * g.vn * dt;
  double sx = l.fs.x, sy = l.fs.y, sz = l.fs.z;
  rotate_into_plane(sx, sy, sz, g, theta);
  const double ksa = p.ks * p.area * dt;
  l.fs = {sx - ksa * g.tx, sy - ksa * g.ty, sz - ksa * g.tz};
  const double wn = wx * g.nx + wy * g.ny + wz * g.nz;
  l.twist = l.twist - p.ks * p.polar * wn * dt;
  double mx = l.bend.x, my = l.bend.y, mz = l.bend.z;
  rotate_into_plane(mx, my, mz, g, theta);
  const double kni = p.kn * p.inertia * dt;
  l.bend = {mx - kni * (wx - wn * g.nx), my - kni * (wy - wn * g.ny), mz - kni * (wz - wn * g.nz)};
}

/// Force of an intact bond with load l on B, acting at the contact point: f = F̄_n n + F̄_s, torques
/// −d_A (n × F̄_s) − M̄ on A and −d_B (n × F̄_s) + M̄ on B, M̄ = M̄_twist n + M̄_bend.
[[gnu::always_inline]] inline void bond_force(const PairGeom& g, const BondLoad& l, PairForce& out) {
  const double cx = g.ny * l.fs.z - g.nz * l.fs.y, cy = g.nz * l.fs.x - g.nx * l.fs.z,
               cz = g.nx * l.fs.y - g.ny * l.fs.x;
  const double mox = l.twist * g.nx + l.bend.x, moy = l.twist * g.ny + l.bend.y,
               moz = l.twist * g.nz + l.bend.z;
  out.f = {l.fn * g.nx + l.fs.x, l.fn * g.ny + l.fs.y, l.fn * g.nz + l.fs.z};
  out.ti = {-g.da * cx - mox, -g.da * cy - moy, -g.da * cz - moz};
  out.tj = {-g.db * cx + mox, -g.db * cy + moy, -g.db * cz + moz};
}

}  // namespace chanfrac::dem
