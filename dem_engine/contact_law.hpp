// Linear frictional contact (PFC linear model / LAMMPS gran/hooke/history semantics) as small
// value objects and pure functions. The World's pair loop calls these; tests call them directly.
#pragma once

#include <cmath>

#include "dem_engine/material.hpp"
#include "dem_engine/vec3.hpp"

namespace chanfrac::dem {

/// Parameters of one linear contact. SI.
struct ContactParams {
  double kn = 0.0;        ///< normal stiffness [N/m]
  double ks = 0.0;        ///< shear stiffness [N/m]
  double friction = 0.0;  ///< Coulomb coefficient μ [-]
};

/// Contact of two particles: k = series(k_A, k_B) from each particle's own stiffness (PFC 4),
/// μ = min(μ_A, μ_B) (DESIGN.md §5).
ContactParams make_contact_params(const Material& a, double radius_a, const Material& b, double radius_b);

/// Viscous dashpots of the contact, LAMMPS gran/hooke/history semantics: rates [1/s] multiplied by
/// the effective mass m* = m_A m_B/(m_A + m_B). gamma_t < 0 means "LAMMPS NULL" = gamma_n/2.
struct ContactDamping {
  double gamma_n = 0.0;  ///< normal [1/s]
  double gamma_t = 0.0;  ///< tangential [1/s]
};

/// Normal force magnitude on the contact, F_n = max(0, k_n δ − m* γ_n v_n) [N], δ overlap [m]
/// (positive when overlapping), v_n the separation rate [m/s] (positive when separating).
/// No tension (DESIGN.md §5).
inline double contact_normal_force(double kn, double overlap, double damp_n, double vn) {
  const double f = kn * overlap - damp_n * vn;
  return f > 0.0 ? f : 0.0;
}

/// Rotates a stored in-plane contact vector h (shear force, bond shear force, bond bending moment)
/// into the current contact plane with unit normal n: the normal component is projected out and the
/// magnitude restored (rotation of the old plane onto the new one, LAMMPS granular history rotation),
/// then h is spun about n by the angle θ = (½(ω_A + ω_B)·n) dt (PFC's rigid-body spin term).
/// `spin_angle` = θ [rad]. Result is in the plane ⟂ n with |h| unchanged to first order in θ.
inline Vec3 rotate_into_plane(const Vec3& h, const Vec3& n, double spin_angle) {
  const double h2 = dot(h, h);
  if (h2 == 0.0) return h;
  Vec3 p = h - dot(h, n) * n;
  const double p2 = dot(p, p);
  if (p2 > 0.0) p *= std::sqrt(h2 / p2);
  return p + spin_angle * cross(n, p);
}

/// Coulomb cap of a shear force: if |F_s| > μ F_n return F_s scaled to μ F_n, else F_s [N].
inline Vec3 coulomb_cap(const Vec3& fs, double mu_fn) {
  const double m2 = dot(fs, fs);
  if (m2 <= mu_fn * mu_fn) return fs;
  return fs * (mu_fn / std::sqrt(m2));
}

/// One incremental step of the shear spring: F_s ← rotate(F_s) − k_s v_t dt, with v_t the tangential
/// relative velocity of B with respect to A at the contact point [m/s]; then the total shear force
/// F_s − m* γ_t v_t is capped at μ F_n and the spring is reset consistently when sliding (LAMMPS).
/// Returns the total shear force on B [N]; `spring` is updated in place.
inline Vec3 contact_shear_update(Vec3& spring, const Vec3& n, double spin_angle, const Vec3& vt, double ks,
                                 double damp_t, double mu_fn, double dt) {
  spring = rotate_into_plane(spring, n, spin_angle) - (ks * dt) * vt;
  const Vec3 total = spring - damp_t * vt;
  const double t2 = dot(total, total);
  if (t2 <= mu_fn * mu_fn) return total;
  const Vec3 capped = total * (t2 > 0.0 ? mu_fn / std::sqrt(t2) : 0.0);
  spring = capped + damp_t * vt;
  return capped;
}

}  // namespace chanfrac::dem
