// Proppant calibration (src/calibration/calibrate_proppant.hpp): the parameter map and the misfit in
// closed form, and the recovery of known grain modulus and bond strength (within 3 %) from a curve the
// DEM made with them, on a small pillar (54 grains of the 40/70 paper-radius size, ~2 s per fit).
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration/calibrate_proppant.hpp"
#include "dem_engine/material_file.hpp"

using namespace chanfrac;
using calibration::PillarCurve;

namespace {

dem::Material reading_d(const char* file) {
  return dem::find_material(dem::load_materials(std::string(CHANFRAC_SOURCE_DIR) + "/data/materials/" + file),
                            "proppant");
}

std::vector<dem::PillarSample> line(double slope, std::vector<double> strains) {
  std::vector<dem::PillarSample> c;
  for (double e : strains) {
    dem::PillarSample p;
    p.strain = e;
    p.stress = slope * e;
    c.push_back(p);
  }
  return c;
}

}  // namespace

TEST_CASE("fit parameters: the grain modulus moves E, E_c and the bond modulus together; S keeps tau/sigma") {
  dem::Material m = reading_d("reading-d.mat");
  m.bond_shear_strength = 2.0 * m.bond_tensile_strength;
  const dem::Material f =
      calibration::with_fit_parameters(m, 1.5 * m.youngs_modulus, 0.1 * m.bond_tensile_strength);
  CHECK(calibration::grain_modulus(f) == doctest::Approx(1.5 * 85e9));
  CHECK(f.contact_modulus == doctest::Approx(1.5 * m.contact_modulus));
  CHECK(f.bond_modulus == doctest::Approx(1.5 * m.bond_modulus));
  CHECK(f.bond_tensile_strength == doctest::Approx(50e6));
  CHECK(f.bond_shear_strength == doctest::Approx(100e6));
  dem::Material lin = reading_d("reading-a.mat");
  CHECK(calibration::grain_modulus(lin) == doctest::Approx(lin.contact_modulus));
  CHECK_THROWS_AS(calibration::with_fit_parameters(m, 0.0, 1e6), std::invalid_argument);
}

TEST_CASE("misfit: linear interpolation of the DEM curve, RMS over the lab points / the lab's peak") {
  const auto dem_curve = line(1e9, {0.001, 0.002, 0.004});
  CHECK(calibration::stress_at(dem_curve, 0.0005) == doctest::Approx(0.5e6));  // from (0, 0)
  CHECK(calibration::stress_at(dem_curve, 0.003) == doctest::Approx(3e6));
  CHECK(calibration::stress_at(dem_curve, 0.01) == doctest::Approx(4e6));  // last stress beyond the end
  PillarCurve lab{{0.0, 0.001, 0.003}, {0.0, 1e6, 3e6}};
  CHECK(calibration::curve_misfit(lab, dem_curve) == doctest::Approx(0.0));
  lab.stress = {0.6e6, 1.6e6, 3.6e6};  // the DEM is 0.6 MPa below everywhere; peak 3.6 MPa
  CHECK(calibration::curve_misfit(lab, dem_curve) == doctest::Approx(0.6 / 3.6));
  lab.stress = {0.0, 1e6, 4e6};  // one point off by 1 MPa of 3: RMS sqrt(1/3) MPa
  CHECK(calibration::curve_misfit(lab, dem_curve) == doctest::Approx(std::sqrt(1.0 / 3.0) / 4.0));
}

TEST_CASE("calibrate-proppant recovers grain modulus and bond strength within 3 % from a DEM curve") {
  // Reading d with weak (50 MPa) bonds as the start; the "lab" curve is the same pillar on the same pack
  // with E = 100 GPa and S = 40 MPa, loaded until just past its peak.
  calibration::ProppantFitSpec spec;
  dem::PillarSpec& t = spec.test;
  t.proppant = reading_d("reading-d-bond50.mat");
  t.pack_proppant = t.proppant;
  t.r_min = 0.21e-3;
  t.r_max = 0.42e-3;
  t.pillar_radius = 1.5e-3;
  t.pillar_height = 2e-3;
  t.concentration = 0.5 * 2650 * 2e-3;  // solid fraction 0.5
  t.strain_rate = 20.0;
  t.max_stress = 500e6;
  t.max_strain = 0.0065;
  t.porosity_stresses.clear();
  dem::PillarSpec truth = t;
  truth.proppant = calibration::with_fit_parameters(t.proppant, 100e9, 40e6);
  const dem::PillarResult made = dem::run_pillar(truth);
  REQUIRE(made.curve.back().tensile_failures + made.curve.back().shear_failures > 0);
  for (std::size_t k = 0; k < made.curve.size(); k += 4) {
    spec.lab.strain.push_back(made.curve[k].strain);
    spec.lab.stress.push_back(made.curve[k].stress);
  }
  spec.modulus_lo = 30e9;
  spec.modulus_hi = 300e9;
  spec.strength_lo = 10e6;
  spec.strength_hi = 200e6;
  int runs = 0;
  const calibration::ProppantFit fit = calibration::calibrate_proppant(spec, [&](const auto& it) {
    ++runs;
    MESSAGE("E " << it.modulus / 1e9 << " GPa, S " << it.strength / 1e6 << " MPa: misfit " << it.misfit);
  });
  CAPTURE(runs);
  CHECK(fit.strength_identified);
  CHECK(calibration::grain_modulus(fit.proppant) == doctest::Approx(100e9).epsilon(0.03));
  CHECK(fit.proppant.bond_tensile_strength == doctest::Approx(40e6).epsilon(0.03));
}
