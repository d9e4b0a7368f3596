// Coefficients of the contact laws of contact_law.hpp from the materials (done once per pair at each
// neighbour-list build; the laws themselves are inline in the header).
#include "dem_engine/contact_law.hpp"

#include <algorithm>
#include <cmath>

namespace chanfrac::dem {
namespace {

double gamma_t_of(const ContactDamping& d) { return d.gamma_t < 0.0 ? 0.5 * d.gamma_n : d.gamma_t; }

/// (1 − ν²)/E and 2 (2 − ν)(1 + ν)/E of one Hertz–Mindlin material.
double normal_compliance(const Material& m) {
  return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
}
double shear_compliance(const Material& m) {
  return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
}

ContactSetup hertz_setup(const HertzConstants& h, double mu, double m_eff, const ContactDamping& d) {
  const double sr = std::sqrt(h.r_star);
  ContactSetup s;
  s.model = ContactModel::kHertzMindlin;
  s.c = {4.0 / 3.0 * h.e_star * sr, 8.0 * h.g_star * sr, mu, m_eff * d.gamma_n * sr,
         m_eff * gamma_t_of(d) * sr};
  return s;
}

}  // namespace

ContactParams make_contact_params(const Material& a, double radius_a, const Material& b, double radius_b) {
  return {series_stiffness(particle_normal_stiffness(a, radius_a), particle_normal_stiffness(b, radius_b)),
          series_stiffness(particle_shear_stiffness(a, radius_a), particle_shear_stiffness(b, radius_b)),
          contact_friction(a, b)};
}

ContactModel pair_contact_model(const Material& a, const Material& b) {
  return a.contact_model == ContactModel::kHertzMindlin && b.contact_model == ContactModel::kHertzMindlin
             ? ContactModel::kHertzMindlin
             : ContactModel::kLinear;
}

HertzConstants hertz_constants(const Material& a, double radius_a, const Material& b, double radius_b) {
  return {1.0 / (normal_compliance(a) + normal_compliance(b)),
          1.0 / (shear_compliance(a) + shear_compliance(b)), radius_a * radius_b / (radius_a + radius_b)};
}

HertzConstants hertz_constants_rigid(const Material& a, double radius_a) {
  return {1.0 / normal_compliance(a), 1.0 / shear_compliance(a), radius_a};
}

ContactSetup make_contact(const Material& a, double radius_a, const Material& b, double radius_b,
                          double m_eff, const ContactDamping& damping) {
  if (pair_contact_model(a, b) == ContactModel::kHertzMindlin) {
    return hertz_setup(hertz_constants(a, radius_a, b, radius_b), contact_friction(a, b), m_eff, damping);
  }
  const ContactParams p = make_contact_params(a, radius_a, b, radius_b);
  ContactSetup s;
  s.c = {p.kn, p.ks, p.friction, m_eff * damping.gamma_n, m_eff * gamma_t_of(damping)};
  return s;
}

ContactSetup make_wall_contact(const Material& a, double radius_a, double wall_kn, double wall_ks,
                               double wall_mu, double m_eff, const ContactDamping& damping) {
  const double mu = std::min(a.friction, wall_mu);
  if (a.contact_model == ContactModel::kHertzMindlin) {
    return hertz_setup(hertz_constants_rigid(a, radius_a), mu, m_eff, damping);
  }
  ContactSetup s;
  s.c = {series_stiffness(particle_normal_stiffness(a, radius_a), wall_kn),
         series_stiffness(particle_shear_stiffness(a, radius_a), wall_ks), mu, m_eff * damping.gamma_n,
         m_eff * gamma_t_of(damping)};
  return s;
}

}  // namespace chanfrac::dem
