// The frictional contact laws, each once, in the form the pair loop inlines (HOOMD EvaluatorPair): pure
// functions of a pair's geometry (pair_geometry.hpp), its coefficients and its shear history. The World's
// pair kernel and its wall contacts call exactly these; tests call them directly.
//   - linear (the paper's; PFC 4 linear model with LAMMPS gran/hooke/history dashpots),
//   - Hertz–Mindlin (LAMMPS gran/hertz/history with granular hertz/material + mindlin coefficients).
// Which one a pair uses is data (Material::contact_model; rule at ContactModel).
#pragma once

#include <cmath>
#include <cstdint>

#include "dem_engine/lanes.hpp"
#include "dem_engine/material.hpp"
#include "dem_engine/pair_geometry.hpp"

namespace chanfrac::dem {

/// Viscous dashpots of the contacts, LAMMPS semantics: rates multiplied by the effective mass
/// m* = m_A m_B/(m_A + m_B) (m* = m against a wall or a fixed particle). Units follow the law:
/// [1/s] for linear (gran/hooke/history), [1/(m·s)] for Hertz–Mindlin (gran/hertz/history, where the
/// dashpot is also scaled by √(R* δ)). gamma_t < 0 means "LAMMPS NULL" = gamma_n/2.
struct ContactDamping {
  double gamma_n = 0.0;  ///< normal
  double gamma_t = 0.0;  ///< tangential
};

/// Coefficients of one contact, computed once per pair at each neighbour-list build (make_contact) and
/// per wall contact each step. Meaning by model:
///   linear:        kn, ks [N/m];            damp_n = m* γ_n, damp_t = m* γ_t [kg/s]
///   Hertz–Mindlin: kn = (4/3) E* √R*, ks = 8 G* √R* [N/m^{3/2}];  damp_n = m* γ_n √R*, damp_t = m* γ_t √R*
/// R = double for one pair, lanes::Vd for several (lanes.hpp).
template <class R>
struct ContactCoefficientsT {
  R kn{};
  R ks{};
  R mu{};  ///< Coulomb coefficient [-]
  R damp_n{};
  R damp_t{};
};
using ContactCoefficients = ContactCoefficientsT<double>;

/// Coefficients of the linear contact of two particles (PFC 4): k = series(k_A, k_B) of each particle's
/// own stiffness (material.hpp), μ = min(μ_A, μ_B) (DESIGN.md §5); no dashpots.
struct ContactParams {
  double kn = 0.0;        ///< normal stiffness [N/m]
  double ks = 0.0;        ///< shear stiffness [N/m]
  double friction = 0.0;  ///< Coulomb coefficient μ [-]
};
ContactParams make_contact_params(const Material& a, double radius_a, const Material& b, double radius_b);

/// The rule for a pair (DESIGN.md §10 reading d): Hertz–Mindlin if both materials are
/// ContactModel::kHertzMindlin, otherwise linear (a Hertz–Mindlin material then contributes its own linear
/// particle stiffness, from its contact_modulus and factors). A particle against a wall: its own model,
/// the wall rigid for Hertz–Mindlin (Wall::kn, ks apply to linear contacts only).
ContactModel pair_contact_model(const Material& a, const Material& b);

/// Effective elastic constants of a Hertz–Mindlin pair (LAMMPS granular hertz/material + mindlin):
///   E* = 1 / ((1 − ν_A²)/E_A + (1 − ν_B²)/E_B),  G* = 1 / (2(2 − ν_A)(1 + ν_A)/E_A + 2(2 − ν_B)(1 +
///   ν_B)/E_B), R* = R_A R_B / (R_A + R_B). A rigid body B (wall): E_B = ∞, R* = R_A. [Pa, Pa, m]
struct HertzConstants {
  double e_star = 0.0;
  double g_star = 0.0;
  double r_star = 0.0;
};
HertzConstants hertz_constants(const Material& a, double radius_a, const Material& b, double radius_b);
HertzConstants hertz_constants_rigid(const Material& a, double radius_a);

/// Coefficients of a contact (model, stiffnesses, friction, dashpots) for effective mass m_eff [kg]
/// (0 = no dashpot, e.g. two fixed bodies). b_is_wall: b is a rigid wall with stiffnesses wall_kn, wall_ks
/// and friction wall_mu (used instead of material b).
struct ContactSetup {
  ContactModel model = ContactModel::kLinear;
  ContactCoefficients c{};
};
ContactSetup make_contact(const Material& a, double radius_a, const Material& b, double radius_b,
                          double m_eff, const ContactDamping& damping);
ContactSetup make_wall_contact(const Material& a, double radius_a, double wall_kn, double wall_ks,
                               double wall_mu, double m_eff, const ContactDamping& damping);

/// Normal force magnitude of the linear contact, F_n = max(0, k_n δ − m* γ_n v_n) [N], δ the overlap
/// (positive when overlapping), v_n the separation rate. No tension (DESIGN.md §5).
template <class R>
[[gnu::always_inline]] inline R contact_normal_force(R kn, R overlap, R damp_n, R vn) {
  const R f = kn * overlap - damp_n * vn;
  return lanes::select(f > 0.0, f, lanes::splat<R>(0.0));
}

/// Coulomb limit of a shear force F_s = (fx, fy, fz): if |F_s| > μ F_n = mu_fn, F_s ← F_s μ F_n/|F_s| and
/// true (sliding), else F_s unchanged and false (per lane for a vector R: the lane mask).
template <class R>
[[gnu::always_inline]] inline auto coulomb_cap(R& fx, R& fy, R& fz, R mu_fn) {
  const R t2 = fx * fx + fy * fy + fz * fz;
  const auto slide = t2 > mu_fn * mu_fn;
  if (lanes::none(slide)) return slide;
  const R s = lanes::select_lazy(
      slide, [&] { return lanes::select(t2 > 0.0, mu_fn / lanes::sqrt(t2), lanes::splat<R>(0.0)); },
      lanes::splat<R>(1.0));
  fx = lanes::select(slide, fx * s, fx);
  fy = lanes::select(slide, fy * s, fy);
  fz = lanes::select(slide, fz * s, fz);
  return slide;
}

/// Linear frictional contact (PFC linear model; LAMMPS gran/hooke/history dashpots), one step:
///   F_n = max(0, k_n δ − m* γ_n v_n)                                       (normal, no tension)
///   h ← rotate_into_plane(h, spin Δt) − k_s v_t Δt                         (shear spring, force on B)
///   F_s = h − m* γ_t v_t; if |F_s| > μ F_n: F_s ← F_s μ F_n/|F_s|, h ← F_s + m* γ_t v_t   (Coulomb, LAMMPS)
/// and the force acts at the contact point (contact_point_force). Requires δ > 0.
/// R = double (h a Vec3, out a PairForce) or lanes::Vd (one pair per lane; out any struct of {x, y, z} in R).
template <class R, class Out>
[[gnu::always_inline]] inline void linear_contact(const PairGeomT<R>& g, const ContactCoefficientsT<R>& c,
                                                  R& hx, R& hy, R& hz, Out& out, double dt) {
  const R fn = contact_normal_force(c.kn, g.overlap, c.damp_n, g.vn);
  rotate_into_plane(hx, hy, hz, g, g.spin * dt);
  const R ksdt = c.ks * dt;
  hx -= ksdt * g.tx;
  hy -= ksdt * g.ty;
  hz -= ksdt * g.tz;
  R fx = hx - c.damp_t * g.tx, fy = hy - c.damp_t * g.ty, fz = hz - c.damp_t * g.tz;
  const auto slide = coulomb_cap(fx, fy, fz, c.mu * fn);
  hx = lanes::select(slide, fx + c.damp_t * g.tx, hx);
  hy = lanes::select(slide, fy + c.damp_t * g.ty, hy);
  hz = lanes::select(slide, fz + c.damp_t * g.tz, hz);
  contact_point_force(g, fn, fx, fy, fz, out);
}
[[gnu::always_inline]] inline void linear_contact(const PairGeom& g, const ContactCoefficients& c, Vec3& h,
                                                  PairForce& out, double dt) {
  linear_contact(g, c, h.x, h.y, h.z, out, dt);
}

/// Hertz–Mindlin contact (LAMMPS gran/hertz/history, coefficients from E*, G*, R* as in its granular
/// hertz/material and mindlin sub-models; Johnson, Contact Mechanics §4 and §7), one step, a = √δ:
///   F_n = max(0, a (k_n δ − d_n v_n)) = (4/3) E* √R* δ^{3/2} − m* γ_n √(R* δ) v_n    (k_n = (4/3) E* √R*)
///   ξ ← rotate_into_plane(ξ, spin Δt) + v_t Δt                    (tangential displacement of B, history)
///   F_s = −a (k_s ξ + d_t v_t),  k_s a = 8 G* √(R* δ) (Mindlin no-slip stiffness)
///   if |F_s| > μ F_n: F_s ← F_s μ F_n/|F_s|,  ξ ← −(F_s/a + d_t v_t)/k_s               (LAMMPS)
/// Requires δ > 0. The history h holds ξ [m] (the linear law's holds a force).
[[gnu::always_inline]] inline void hertz_mindlin_contact(const PairGeom& g, const ContactCoefficients& c,
                                                         Vec3& h, PairForce& out, double dt) {
  const double a = std::sqrt(g.overlap);
  const double fn_raw = a * (c.kn * g.overlap - c.damp_n * g.vn);
  const double fn = fn_raw > 0.0 ? fn_raw : 0.0;
  double hx = h.x, hy = h.y, hz = h.z;
  rotate_into_plane(hx, hy, hz, g, g.spin * dt);
  hx += g.tx * dt;
  hy += g.ty * dt;
  hz += g.tz * dt;
  double fx = -a * (c.ks * hx + c.damp_t * g.tx), fy = -a * (c.ks * hy + c.damp_t * g.ty),
         fz = -a * (c.ks * hz + c.damp_t * g.tz);
  if (coulomb_cap(fx, fy, fz, c.mu * fn) && c.ks > 0.0 && a > 0.0) {
    hx = -(fx / a + c.damp_t * g.tx) / c.ks;
    hy = -(fy / a + c.damp_t * g.ty) / c.ks;
    hz = -(fz / a + c.damp_t * g.tz) / c.ks;
  }
  h = {hx, hy, hz};
  contact_point_force(g, fn, fx, fy, fz, out);
}

/// The contact of `model` (the pair's, from pair_contact_model).
[[gnu::always_inline]] inline void contact_force(ContactModel model, const PairGeom& g,
                                                 const ContactCoefficients& c, Vec3& h, PairForce& out,
                                                 double dt) {
  if (model == ContactModel::kHertzMindlin) {
    hertz_mindlin_contact(g, c, h, out, dt);
  } else {
    linear_contact(g, c, h, out, dt);
  }
}

/// Normal tangent stiffness dF_n/dδ of a contact at overlap δ [N/m]: k_n (linear); (3/2) k_n √δ =
/// 2 E* √(R* δ) (Hertz–Mindlin; 0 when not overlapping). For servo gains and critical time steps.
inline double contact_normal_stiffness(ContactModel model, const ContactCoefficients& c, double overlap) {
  if (model != ContactModel::kHertzMindlin) return c.kn;
  return overlap > 0.0 ? 1.5 * c.kn * std::sqrt(overlap) : 0.0;
}
/// Shear tangent stiffness [N/m]: k_s (linear); k_s √δ = 8 G* √(R* δ) (Hertz–Mindlin).
inline double contact_shear_stiffness(ContactModel model, const ContactCoefficients& c, double overlap) {
  if (model != ContactModel::kHertzMindlin) return c.ks;
  return overlap > 0.0 ? c.ks * std::sqrt(overlap) : 0.0;
}

}  // namespace chanfrac::dem
