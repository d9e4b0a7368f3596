// Effective closure stress, pore pressure and the production estimate of design_well
// (design/design_well.cpp, design/well_production.hpp), against closed forms on the linear table.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "design/design.hpp"
#include "design/well_production.hpp"
#include "model/conductivity.hpp"
#include "support/synthetic_table.hpp"

using namespace chanfrac;
using surrogate::Field;
using surrogate::Mesh;

namespace {

double lin_response(Field f, const Mesh& m, double c, double E, double tau, double sigma) {
  if (f == Field::porosity) return 0.36 - 0.001 * sigma / 1e6;
  return testing::plausible_response(f, m, c, E, tau, sigma);
}

const surrogate::Surrogate& table() {
  static const surrogate::Surrogate s(testing::make_synthetic_table(testing::small_axes(), lin_response));
  return s;
}

/// A channel well at 50 MPa, 34 GPa, 30/50, 8 kg/m² (read by the well reader: GCC 12's -Wrestrict
/// misfires on assigning short literals to the strings of a value-initialised Well).
wells::Well base_well() {
  const auto f = wells::parse_wells(
      "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh,concentration_kg_m2\nW,channel,50,34,30/50,8\n",
      "w.csv");
  REQUIRE(f.wells.size() == 1);
  return f.wells[0];
}

bool has(const std::vector<std::string>& v, const std::string& piece) {
  for (const auto& s : v) {
    if (s.find(piece) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("bottom-hole flowing pressure: the table is read at sigma_hmin - p_wf, and the output says so") {
  wells::Well w = base_well();
  const design::Result plain = design::design_well(table(), w, {});
  CHECK(plain.conditions.stress_Pa == 50e6);
  CHECK(plain.stress_basis.find("the paper's choice") != std::string::npos);
  w.flowing_pressure_Pa = 20e6;
  const design::Result eff = design::design_well(table(), w, {});
  CHECK(eff.conditions.stress_Pa == doctest::Approx(30e6));
  CHECK(eff.min_horizontal_stress_Pa == 50e6);
  CHECK(eff.stress_basis.find("sigma_eff = sigma_hmin - p_wf") != std::string::npos);
  // the design at σ_eff is the design at 30 MPa
  wells::Well at30 = base_well();
  at30.min_horizontal_stress_Pa = 30e6;
  CHECK(eff.K_star_m3 == doctest::Approx(design::design_well(table(), at30, {}).K_star_m3).epsilon(1e-12));
  w.flowing_pressure_Pa = 55e6;  // above σ_hmin
  CHECK_THROWS_AS(design::design_well(table(), w, {}), std::invalid_argument);
}

TEST_CASE("pore pressure from depth and pressure coefficient; warned when it reaches sigma_hmin") {
  wells::Well w = base_well();  // A11-X1's numbers: 3578-3670 m, 1.48 g/cm3, sigma_hmin 50 MPa
  w.depth_top_m = 3578.0;
  w.depth_bottom_m = 3670.0;
  w.pressure_coefficient_lo_g_cm3 = 1.48;
  w.pressure_coefficient_hi_g_cm3 = 1.48;
  const design::Result r = design::design_well(table(), w, {});
  REQUIRE(r.pore_pressure_Pa.has_value());
  CHECK(r.pore_pressure_Pa->lo == doctest::Approx(1480.0 * 9.80665 * 3624.0));
  CHECK(has(r.warnings, "reaches sigma_hmin"));
  w.pressure_coefficient_lo_g_cm3 = 1.0;
  w.pressure_coefficient_hi_g_cm3 = 1.2;
  const design::Result ok = design::design_well(table(), w, {});
  CHECK(ok.pore_pressure_Pa->hi == doctest::Approx(1200.0 * 9.80665 * 3624.0));
  CHECK_FALSE(has(ok.warnings, "sigma_hmin ="));
}

TEST_CASE("conventional pack (analytical fallback): uniform layer, K = k_p(phi) w") {
  const design::ConventionalPack c = design::conventional_pack_analytical(4.0, 0.3, 0.45e-3, 2650.0);
  CHECK(c.thickness_m == doctest::Approx(4.0 / (2650.0 * 0.7)));
  const double kp = 0.45e-3 * 0.45e-3 * 0.027 / (180.0 * 0.49);
  CHECK(c.K_m3 == doctest::Approx(kp * c.thickness_m));
  CHECK_FALSE(c.from_table);
  CHECK_THROWS_AS(design::conventional_pack_analytical(4.0, 1.0, 0.45e-3), std::invalid_argument);
}

TEST_CASE("production: x_f from the proppant volume, F_CD, folds and the channel / conventional ratio") {
  wells::Well w = base_well();
  w.permeability_m2 = 5e-15;
  w.proppant_volume_m3 = 50.0;
  w.pay_zone_m = 25.0;
  w.t_p_s = 120.0;
  w.t_f_s = 100.0;
  const design::Result r = design::design_well(table(), w, {});
  REQUIRE(r.production.has_value());
  const auto& e = *r.production;
  const double tau = 1.2, a = tau / (1 + tau);
  CHECK(e.reference_tau == doctest::Approx(tau));
  CHECK(e.half_length_m == doctest::Approx(50.0 / (2 * 25.0 * 6e-3 * a)));
  REQUIRE(e.channel.size() == 3);
  CHECK(e.channel[0].label == "pumped");
  CHECK(e.channel[0].fcd == doctest::Approx(r.at_pumped->k.K / (5e-15 * e.half_length_m)));
  // conventional: same mass c a, porosity of the table at σ (0.36 − 0.05 = 0.31)
  CHECK(e.conventional.areal_mass_kg_m2 == doctest::Approx(8.0 * a));
  CHECK(e.conventional.porosity == doctest::Approx(0.31));
  CHECK(e.ratio == doctest::Approx(e.channel[0].folds / e.conventional_point.folds));
  CHECK(e.ratio > 1.0);
  // a given half-length wins
  w.half_length_m = 100.0;
  const design::Result g = design::design_well(table(), w, {});
  CHECK(g.production->half_length_m == 100.0);
  CHECK(g.production->half_length_basis == "given");
  // no permeability: no estimate, and a note says why
  w.permeability_m2.reset();
  const design::Result n = design::design_well(table(), w, {});
  CHECK_FALSE(n.production.has_value());
  CHECK(has(n.notes, "permeability_mD"));
}
