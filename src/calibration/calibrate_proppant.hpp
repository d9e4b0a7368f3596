#pragma once
// Calibration of the proppant's free micro-parameters to a pillar-compression curve (paper §3.1(2),
// Fig. 6: the paper calibrates Table 2 this way against its lab curve; docs/model-identification.md §9).
//
// The two parameters (DESIGN.md §10, reading d): the grain modulus M — Hertz–Mindlin grains: their Young's
// modulus E; linear grains: the contact modulus E_c — with the bond modulus tied to it (reading d: Ē = E;
// Table 1/2: Ē_c = E_c), and the bond strength S = σ̄_c with τ̄_c / σ̄_c kept. They are the ones a user with
// another proppant (M) or another fibre (S) changes, and the ones one curve can tell apart: every force of
// the model (Hertz, Mindlin, Coulomb, linear springs, bonds) is proportional to M at a given displacement,
// so before the first failure the curve is σ = M f(ε) (M sets the slope) and S / M sets the strain at which
// bonds fail and the curve bends over (S sets the peak). The bond modulus apart from M is not in the fit:
// bonds and grain contacts both only stiffen the pre-failure curve, so one curve cannot separate them.
// A curve that never reaches a bond failure identifies M only; the fit then reports S as not identified,
// with the largest bond stress reached as its lower bound.
//
// Method: every iterate runs the pillar (dem_engine/scenario_pillar.hpp) on one pack, built once with the
// start material (the pack's positions depend on the stiffness it is expanded with), to the last lab
// strain the stage compares. The misfit compares the running maxima of the two curves at the lab's
// strains (curve_misfit). Two 1-D NLopt LN_BOBYQA fits (derivative-free, bounded, in ln of the
// parameter): stage 1 fits M to the lab points before the curve first passes half its peak, with S at
// its upper bound (bonds intact where the bounds allow); stage 2 fits S at that M to the curve up to its
// peak (the whole curve if it never turns down). Why not the whole curve: a pillar of a few hundred
// grains softens by discrete collapses whose order and size change chaotically with the parameters (a
// 0.07 % change of S moves the misfit of the whole curve between 0.011 and 0.033), so the post-peak
// points make the misfit a landscape of pits that a local method stops in; before the peak the curve
// follows the parameters. A joint 2-D fit of the raw curve was tried first and stopped 24 % from the
// true M (docs/model-identification.md §9).
#include <cstddef>
#include <functional>
#include <vector>

#include "calibration/pillar_curve.hpp"
#include "dem_engine/material.hpp"
#include "dem_engine/scenario_pillar.hpp"

namespace chanfrac::calibration {

/// The grain modulus M of the fit: youngs_modulus (Hertz–Mindlin) or contact_modulus (linear) [Pa].
double grain_modulus(const dem::Material& m);

/// `m` with grain modulus `modulus` (contact_modulus, youngs_modulus if Hertz–Mindlin, and bond_modulus all
/// scaled by modulus / grain_modulus(m)) and bond tensile strength `strength` (the shear strength scaled by
/// the same factor; set equal to it if the tensile strength was 0). Throws std::invalid_argument if either
/// is not > 0.
dem::Material with_fit_parameters(dem::Material m, double modulus, double strength);

/// The DEM curve's stress at `strain`: linear between its points, from (0, 0) to the first one, and its
/// last stress beyond its last point [Pa].
double stress_at(const std::vector<dem::PillarSample>& curve, double strain);

/// RMS over the lab points of (DEM stress − lab stress), divided by the lab's largest stress [-].
double curve_misfit(const PillarCurve& lab, const std::vector<dem::PillarSample>& curve);

struct ProppantFitSpec {
  dem::PillarSpec test;     ///< the pillar; test.proppant holds the start values (max_strain, max_stress and
                            ///< porosity_stresses are replaced)
  PillarCurve lab;          ///< the curve to fit
  double modulus_lo = 0.0;  ///< bounds of M [Pa]
  double modulus_hi = 0.0;
  double strength_lo = 0.0;  ///< bounds of S [Pa]
  double strength_hi = 0.0;
  double xtol = 1e-3;        ///< stop when a step changes ln M and ln S by less than this [-]
  int max_evaluations = 60;  ///< DEM runs at most
};

struct ProppantFitIterate {
  int stage = 1;          ///< 1: M on the rising part; 2: S on the curve up to its peak
  double modulus = 0.0;   ///< M [Pa]
  double strength = 0.0;  ///< S [Pa]
  double misfit = 0.0;
  dem::PillarResult result;
};

struct ProppantFit {
  std::vector<ProppantFitIterate> iterates;
  std::size_t best = 0;              ///< index of the smallest misfit
  dem::Material proppant;            ///< start material with the best M and (if identified) S
  bool strength_identified = false;  ///< the best run broke at least one bond
  double strength_lower_bound = 0.0;  ///< not identified: the largest bond σ̄ reached (S must exceed it) [Pa]
  std::size_t pack_particles = 0;
  double pack_solid_fraction = 0.0;
};

using ProppantFitCallback = std::function<void(const ProppantFitIterate&)>;

/// Throws std::invalid_argument naming the field, its value and the allowed range (bounds not 0 < lo < hi,
/// a start value not > 0, xtol or max_evaluations out of range, the pillar spec's own checks). A start
/// value outside its bounds is allowed: the fit starts at the nearest bound.
void validate(const ProppantFitSpec& spec);

/// Fits M and S (see the file comment). Throws what validate throws, and std::runtime_error if NLopt fails.
ProppantFit calibrate_proppant(const ProppantFitSpec& spec, const ProppantFitCallback& progress = {});

}  // namespace chanfrac::calibration
