// Rock triaxial scenario: fit helper, input checks, and physics invariants of the bonded BCC model
// that hold exactly (E ∝ E_c; scale-free in R) plus the calibrated material file's promise.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem_engine/material_file.hpp"
#include "dem_engine/scenario_triaxial.hpp"

using namespace chanfrac::dem;

namespace {

Material paper_rock() {
  return find_material(load_materials(std::string(CHANFRAC_SOURCE_DIR) + "/data/materials/paper.mat"),
                       "rock");
}

/// A small unconfined sample (R = 1 mm, D = 12 mm, H = 24 mm: 280 particles), elastic part only.
TriaxialSpec small_sample() {
  TriaxialSpec s;
  s.rock = paper_rock();
  s.particle_radius = 1e-3;
  s.diameter = 12e-3;
  s.height = 24e-3;
  s.strain_rate = 5.0;
  s.max_strain = 0.002;  // before the first bond failure (~0.4 % here)
  s.threads = 1;
  return s;
}

}  // namespace

TEST_CASE("least_squares_slope: exact on a line, NaN without spread or with bad sizes") {
  CHECK(least_squares_slope({0, 1, 2, 3}, {1, 3, 5, 7}) == doctest::Approx(2.0));
  CHECK(std::isnan(least_squares_slope({1, 1, 1}, {0, 1, 2})));
  CHECK(std::isnan(least_squares_slope({1}, {1})));
  CHECK(std::isnan(least_squares_slope({1, 2}, {1})));
}

TEST_CASE("triaxial: bad specs name the field") {
  TriaxialSpec s = small_sample();
  s.diameter = 3e-3;
  CHECK_THROWS_WITH_AS(run_triaxial(s), doctest::Contains("diameter"), std::invalid_argument);
  s = small_sample();
  s.strain_rate = 0.0;
  CHECK_THROWS_WITH_AS(run_triaxial(s), doctest::Contains("strain_rate"), std::invalid_argument);
  s = small_sample();
  s.e_window_lo = 0.6;
  CHECK_THROWS_WITH_AS(run_triaxial(s), doctest::Contains("e_window"), std::invalid_argument);
  s = small_sample();
  s.confining_stress = -1.0;
  CHECK_THROWS_WITH_AS(run_triaxial(s), doctest::Contains("confining_stress"), std::invalid_argument);
}

TEST_CASE("triaxial: E is linear in E_c and nu does not depend on it (linear springs, no failure yet)") {
  TriaxialSpec s = small_sample();
  s.contact_modulus = 5.7e9;
  const TriaxialResult a = run_triaxial(s);
  s.contact_modulus = 11.4e9;
  s.strain_rate *= std::sqrt(0.5);  // same strain per step: Δt ∝ 1/√E_c
  s.max_strain *= 0.5;              // same stresses
  const TriaxialResult b = run_triaxial(s);
  REQUIRE(a.fit_points >= 5);
  REQUIRE(b.fit_points >= 5);
  CHECK(a.curve.back().tensile_failures + a.curve.back().shear_failures == 0);
  CHECK(b.young_modulus / a.young_modulus == doctest::Approx(2.0).epsilon(0.01));
  CHECK(b.poisson_ratio == doctest::Approx(a.poisson_ratio).epsilon(0.01));
  CHECK(a.poisson_ratio > 0.2);
  CHECK(a.poisson_ratio < 0.45);
  CHECK(a.young_modulus_platen == doctest::Approx(a.young_modulus).epsilon(0.05));
}

TEST_CASE("triaxial: the model is scale-free, E and nu depend on R only through D/R and H/R") {
  TriaxialSpec s = small_sample();
  const TriaxialResult a = run_triaxial(s);
  s.particle_radius *= 0.5;
  s.diameter *= 0.5;
  s.height *= 0.5;
  s.strain_rate *= 2.0;  // Δt ∝ R: the same strain per step
  const TriaxialResult b = run_triaxial(s);
  CHECK(b.particles == a.particles);
  CHECK(b.young_modulus == doctest::Approx(a.young_modulus).epsilon(1e-6));
  CHECK(b.poisson_ratio == doctest::Approx(a.poisson_ratio).epsilon(1e-6));
}

TEST_CASE("triaxial: confinement is held by the servo walls") {
  TriaxialSpec s = small_sample();
  s.confining_stress = 5e6;
  s.lateral_walls = 12;  // 24 walls on a 12 mm sample of 1 mm grains: some walls touch no grain
  const TriaxialResult r = run_triaxial(s);
  CHECK(r.consolidated);
  REQUIRE(!r.curve.empty());
  CHECK(r.curve.back().lateral_stress == doctest::Approx(5e6).epsilon(0.05));
  CHECK(r.curve.front().deviator > 0.0);
}

TEST_CASE("calibrated material file: a short triaxial run gives the promised E within 10 %") {
  const std::string path = std::string(CHANFRAC_SOURCE_DIR) + "/data/materials/calibrated-E32.mat";
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(),
                  "missing " << path << " (made by chanfrac dem calibrate-rock --target-E-GPa 32)");
  double promised = 0.0;
  std::string line;
  while (std::getline(in, line)) {
    const std::string key = "# promise: young_modulus_GPa = ";
    if (line.rfind(key, 0) == 0) promised = std::stod(line.substr(key.size())) * 1e9;
  }
  REQUIRE(promised > 0.0);
  // The calibration's sample (data/dem/triaxial-calibrate.toml: R = 1 mm, D = 25 mm, H = 50 mm,
  // unconfined, 5 /s), run only through its elastic part.
  TriaxialSpec s;
  s.rock = find_material(load_materials(path), "rock");
  s.particle_radius = 1e-3;
  s.diameter = 25e-3;
  s.height = 50e-3;
  s.strain_rate = 5.0;
  s.max_strain = 0.0015;
  s.threads = 1;
  const TriaxialResult r = run_triaxial(s);
  CAPTURE(r.young_modulus);
  CAPTURE(promised);
  CHECK(std::abs(r.young_modulus / promised - 1.0) <= 0.10);
}
