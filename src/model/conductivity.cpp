// Analytical conductivity model (paper Eqs. 5–13); see conductivity.hpp for the formulas.
#include "model/conductivity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dem_engine/cell_geometry.hpp"
#include "model/gsl.hpp"
#include "model/require.hpp"

namespace chanfrac::model {

namespace {
constexpr double pi = std::numbers::pi;
}  // namespace

// Eq. 5 has one home, dem_engine/cell_geometry.hpp (std-only, inline), shared with the DEM scenario.
// The analytical model admits the open interval only: at r/l = 1/2 the channels vanish.
double tau_from_r_over_l(double r_over_l) {
  detail::require_open("r/l", r_over_l, 0.0, 0.5);
  return dem::tau_from_r_over_l(r_over_l);
}

double r_over_l_from_tau(double tau) {
  detail::require_open("tau", tau, 0.0, tau_max);
  return dem::r_over_l_from_tau(tau);
}

double pillar_permeability(double d_ave_m, double porosity) {
  detail::require_positive("d_ave [m]", d_ave_m);
  detail::require_open("porosity", porosity, 0.0, 1.0);
  const double solid = 1.0 - porosity;
  return d_ave_m * d_ave_m * porosity * porosity * porosity / (180.0 * solid * solid);
}

double conventional_conductivity(double porosity, double aperture_m, double d_ave_m) {
  detail::require_positive("layer aperture w [m]", aperture_m);
  return pillar_permeability(d_ave_m, porosity) * aperture_m;
}

double channel_permeability(double aperture_m) {
  detail::require_positive("channel aperture w_f [m]", aperture_m);
  return aperture_m * aperture_m / 12.0;
}

double fracture_permeability(double k_p, double k_f, double r_over_l) {
  detail::require_non_negative("k_p [m^2]", k_p);
  detail::require_positive("k_f [m^2]", k_f);
  detail::require_open("r/l", r_over_l, 0.0, 0.5);
  const double rho = r_over_l;
  const double tail = 1.0 - 2.0 * rho;  // strips y in (r, l/2) miss the pillar: k_i = k_f
  if (k_p == k_f) return k_f;           // homogeneous cell
  if (k_p == 0.0) return k_f * tail;    // impermeable pillar: the strips through it carry nothing

  // Dimensionless y-form, y = r sin θ (so x(y) = √(r² − y²) = r cos θ, dy = r cos θ dθ),
  // κ = k_p/k_f, c = 2 (1 − κ) r/l:
  //   k_0/k_f = 2 (r/l) ∫₀^{π/2} κ cos θ / (κ + c cos θ) dθ + (1 − 2 r/l).
  // In plain y the integrand has a square-root cusp at y = r (dx/dy → −∞) and, for κ ≪ 1, a boundary
  // layer of width ~(κ/c)² r there; QAGS then stops with GSL_EROUND (κ = 1e-6, r/l ≥ 0.3). In θ the
  // integrand is analytic on [0, π/2] and the layer is only ~κ/c wide. κ + c cos θ ≥ min(κ, κ + c) > 0
  // for every κ > 0 and 0 < r/l < 1/2, so there is no singularity.
  const double kappa = k_p / k_f;
  const double c = 2.0 * (1.0 - kappa) * rho;
  const auto integrand = [kappa, c](double theta) {
    const double cos_t = std::cos(theta);
    return kappa * cos_t / (kappa + c * cos_t);
  };
  // Error target: 1e-12 relative on k_0 itself. The integral is ≥ κ/(κ + max(c, 0)) (the integrand is
  // ≥ that times cos θ), a lower bound of k_0/k_f and so an absolute tolerance that cannot be too loose.
  constexpr double rel = 1e-12;
  const double g_lower = tail + 2.0 * rho * kappa / (kappa + std::max(c, 0.0));
  gsl::QuadratureTolerance tol;
  tol.rel = rel;
  tol.abs = rel * g_lower / (2.0 * rho);
  const gsl::Integral integral = gsl::integrate_qags(integrand, 0.0, pi / 2.0, tol);
  return k_f * (tail + 2.0 * rho * integral.value);
}

double conductivity(double k_0, double aperture_m) {
  detail::require_non_negative("k_0 [m^2]", k_0);
  detail::require_positive("channel aperture w_f [m]", aperture_m);
  return k_0 * aperture_m;
}

double lambda_ratio(double E_Pa, double sigma_Pa) {
  detail::require_positive("E [Pa]", E_Pa);
  detail::require_positive("closure stress [Pa]", sigma_Pa);
  return E_Pa / sigma_Pa;
}

Conductivity evaluate(double porosity, double aperture_m, double d_ave_m, double r_over_l) {
  Conductivity out{};
  out.k_p = pillar_permeability(d_ave_m, porosity);
  out.k_f = channel_permeability(aperture_m);
  out.k_0 = fracture_permeability(out.k_p, out.k_f, r_over_l);
  out.K = conductivity(out.k_0, aperture_m);
  return out;
}

}  // namespace chanfrac::model
