// Proppant calibration to a pillar curve (see calibrate_proppant.hpp): parameters, misfit, the fit.
#include "calibration/calibrate_proppant.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "design/nlopt.hpp"

namespace chanfrac::calibration {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& range) {
  throw std::invalid_argument(
      fmt::format("calibrate-proppant: {} = {} outside the allowed range {}", field, value, range));
}

void check_bounds(const char* lo_name, double lo, const char* hi_name, double hi) {
  if (!(lo > 0.0) || !std::isfinite(lo)) bad(lo_name, lo, "> 0");
  if (!(hi > lo) || !std::isfinite(hi)) bad(hi_name, hi, fmt::format("> {} = {}", lo_name, lo));
}

}  // namespace

double grain_modulus(const dem::Material& m) {
  return m.contact_model == dem::ContactModel::kHertzMindlin ? m.youngs_modulus : m.contact_modulus;
}

dem::Material with_fit_parameters(dem::Material m, double modulus, double strength) {
  if (!(modulus > 0.0)) bad("grain modulus", modulus, "> 0 Pa");
  if (!(strength > 0.0)) bad("bond strength", strength, "> 0 Pa");
  const double f = modulus / grain_modulus(m);
  m.contact_modulus *= f;
  m.bond_modulus *= f;
  if (m.contact_model == dem::ContactModel::kHertzMindlin) m.youngs_modulus *= f;
  if (m.bond_tensile_strength > 0.0) {
    m.bond_shear_strength *= strength / m.bond_tensile_strength;
  } else {
    m.bond_shear_strength = strength;
  }
  m.bond_tensile_strength = strength;
  return m;
}

double stress_at(const std::vector<dem::PillarSample>& curve, double strain) {
  double e0 = 0.0;
  double s0 = 0.0;
  for (const dem::PillarSample& p : curve) {
    if (strain <= p.strain) {
      const double de = p.strain - e0;
      return de > 0.0 ? s0 + (p.stress - s0) * (strain - e0) / de : p.stress;
    }
    e0 = p.strain;
    s0 = p.stress;
  }
  return s0;
}

double curve_misfit(const PillarCurve& lab, const std::vector<dem::PillarSample>& curve) {
  double sum = 0.0;
  double lab_top = 0.0;
  double dem_top = 0.0;
  for (std::size_t i = 0; i < lab.strain.size(); ++i) {
    lab_top = std::max(lab_top, lab.stress[i]);
    dem_top = std::max(dem_top, stress_at(curve, lab.strain[i]));
    sum += (dem_top - lab_top) * (dem_top - lab_top);
  }
  return std::sqrt(sum / static_cast<double>(lab.strain.size())) / lab_top;
}

void validate(const ProppantFitSpec& s) {
  dem::validate(s.test);
  if (s.lab.strain.size() < 3 || s.lab.stress.size() != s.lab.strain.size())
    bad("lab curve points", static_cast<double>(s.lab.strain.size()), ">= 3 (strain and stress alike)");
  check_bounds("modulus_lo", s.modulus_lo, "modulus_hi", s.modulus_hi);
  check_bounds("strength_lo", s.strength_lo, "strength_hi", s.strength_hi);
  if (!(grain_modulus(s.test.proppant) > 0.0) || !(s.test.proppant.bond_tensile_strength > 0.0)) {
    bad("start grain modulus and bond strength",
        std::min(grain_modulus(s.test.proppant), s.test.proppant.bond_tensile_strength),
        "> 0 (the start material)");
  }
  if (!(s.xtol > 0.0 && s.xtol < 1.0)) bad("xtol", s.xtol, "(0, 1)");
  if (s.max_evaluations < 4 || s.max_evaluations > 10000)
    bad("max_evaluations", s.max_evaluations, "[4, 10000]");
}

namespace {

/// The first n lab points.
PillarCurve prefix(const PillarCurve& lab, std::size_t n) {
  PillarCurve part;
  part.strain.assign(lab.strain.begin(), lab.strain.begin() + static_cast<std::ptrdiff_t>(n));
  part.stress.assign(lab.stress.begin(), lab.stress.begin() + static_cast<std::ptrdiff_t>(n));
  return part;
}

/// The lab points before the curve first passes half its peak stress: the pre-failure part that fixes M.
PillarCurve rising_part(const PillarCurve& lab) {
  const double top = *std::max_element(lab.stress.begin(), lab.stress.end());
  std::size_t n = 0;
  while (n < lab.strain.size() && lab.stress[n] <= 0.5 * top) ++n;
  return prefix(lab, std::max<std::size_t>(n, 2));
}

/// The lab points up to and including its peak stress: the rising curve with its failures.
PillarCurve up_to_peak(const PillarCurve& lab) {
  const auto peak = std::max_element(lab.stress.begin(), lab.stress.end());
  return prefix(lab, static_cast<std::size_t>(peak - lab.stress.begin()) + 1);
}

}  // namespace

ProppantFit calibrate_proppant(const ProppantFitSpec& spec, const ProppantFitCallback& progress) {
  validate(spec);
  const dem::Material& start = spec.test.proppant;
  dem::PillarSpec test = spec.test;
  test.pack_proppant = start;
  test.max_strain = std::min(0.94, spec.lab.strain.back() * (1.0 + 1e-9));
  test.max_stress = 10.0 * *std::max_element(spec.lab.stress.begin(), spec.lab.stress.end());
  test.porosity_stresses.clear();
  const dem::PackResult pack = dem::build_pillar_pack(test);

  ProppantFit fit;
  fit.pack_particles = pack.spheres.radii.size();
  fit.pack_solid_fraction = pack.solid_fraction;
  const auto run = [&](double modulus, double strength, const PillarCurve& against, int stage) {
    test.max_strain =
        std::min(0.94, against.strain.back() * (1.0 + 1e-9));  // no step beyond what is compared
    ProppantFitIterate it;
    it.stage = stage;
    it.modulus = modulus;
    it.strength = strength;
    test.proppant = with_fit_parameters(start, modulus, strength);
    it.result = dem::run_pillar(test, pack);
    it.misfit = curve_misfit(against, it.result.curve);
    fit.iterates.push_back(std::move(it));
    if (progress) progress(fit.iterates.back());
    return fit.iterates.back().misfit;
  };
  // Stage 1: M on the rising part, bonds at the strongest bound (as few failures as the bounds allow).
  const PillarCurve rising = rising_part(spec.lab);
  const double m0 = grain_modulus(start);
  const auto m_fit = design::nlopt::minimise_bounded(
      [&](const std::vector<double>& x) { return run(m0 * std::exp(x[0]), spec.strength_hi, rising, 1); },
      {std::log(spec.modulus_lo / m0)}, {std::log(spec.modulus_hi / m0)}, {0.0}, spec.xtol,
      spec.max_evaluations);
  const double modulus = m0 * std::exp(m_fit.x[0]);
  // Stage 2: S on the curve up to its peak (its running maximum, curve_misfit) at that M.
  const PillarCurve to_peak = up_to_peak(spec.lab);
  const double s0 = start.bond_tensile_strength;
  design::nlopt::minimise_bounded(
      [&](const std::vector<double>& x) { return run(modulus, s0 * std::exp(x[0]), to_peak, 2); },
      {std::log(spec.strength_lo / s0)}, {std::log(spec.strength_hi / s0)}, {0.0}, spec.xtol,
      spec.max_evaluations);
  fit.best = fit.iterates.size() - 1;
  for (std::size_t k = 0; k < fit.iterates.size(); ++k) {
    if (fit.iterates[k].stage == 2 && fit.iterates[k].misfit < fit.iterates[fit.best].misfit) fit.best = k;
  }
  const ProppantFitIterate& b = fit.iterates[fit.best];
  const dem::PillarSample& last = b.result.curve.back();
  fit.strength_identified = last.tensile_failures + last.shear_failures > 0;
  if (fit.strength_identified) {
    fit.proppant = with_fit_parameters(start, b.modulus, b.strength);
  } else {
    fit.proppant = with_fit_parameters(start, b.modulus, s0);
    const double shear_ratio = start.bond_shear_strength > 0.0 ? s0 / start.bond_shear_strength : 1.0;
    for (const dem::PillarState& st : b.result.states) {
      fit.strength_lower_bound =
          std::max({fit.strength_lower_bound, st.max_bond_sigma, st.max_bond_tau * shear_ratio});
    }
  }
  return fit;
}

}  // namespace chanfrac::calibration
