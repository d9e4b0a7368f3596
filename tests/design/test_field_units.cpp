// Field units in the well file (wells/field_units.hpp): the same wells in SI and in field units give
// the same design to 1e-9 relative; plausibility limits name the likely unit; one unit per quantity;
// every field value is echoed converted; the template reads back and designs.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "design/design.hpp"
#include "model/units.hpp"
#include "support/synthetic_table.hpp"
#include "wells/field_units.hpp"
#include "wells/wells.hpp"

using namespace chanfrac;
using surrogate::Field;
using surrogate::Mesh;

namespace {

const surrogate::Surrogate& table() {
  static const surrogate::Surrogate s(
      testing::make_synthetic_table(testing::small_axes(), testing::saturating_response));
  return s;
}

/// Two wells in field columns (round field values), and the same wells in SI columns: each value
/// converted to the SI column's unit with the test's own factor (below, from the units' definitions, not
/// from the code under test) and written with 17 digits (round trip exact). A wrong factor in the reader
/// therefore changes the field well alone, and the designs part.
struct Files {
  std::string si, field;
};
Files files() {
  const char* fixed =
      "id,type,mesh,permeability_mD,pressure_coefficient_lo_g_cm3,t_p_min,t_f_min,proppant_volume_m3";
  // Exact definitions: 1 lb = 0.45359237 kg, 1 ft = 0.3048 m, 1 in = 0.0254 m, g_n = 9.80665 m/s²,
  // 1 bbl = 42 US gal = 42 × 231 in³; psi = lbf/in².
  const double psi_MPa = 0.45359237 * 9.80665 / (0.0254 * 0.0254) * 1e-6;
  const double lb_ft2_kg_m2 = 0.45359237 / (0.3048 * 0.3048);
  const double bbl_m3 = 42.0 * 231.0 * 0.0254 * 0.0254 * 0.0254;
  struct Q {
    const char* column;
    double a, b;         ///< the two wells' values in the field column's unit
    double field_to_si;  ///< the field unit in the SI column's unit
  };
  const Q qs[] = {{"min_horizontal_stress_MPa", 7540.0, 6020.0, psi_MPa},
                  {"modulus_GPa", 4.93, 4.38, psi_MPa * 1e3},
                  {"concentration_kg_m2", 1.6, 1.45, lb_ft2_kg_m2},
                  {"depth_top_m", 11852.0, 9678.0, 0.3048},
                  {"depth_bottom_m", 12509.0, 9846.0, 0.3048},
                  {"pay_zone_m", 78.4, 101.7, 0.3048},
                  {"pump_rate_m3_min", 34.6, 39.0, bbl_m3},
                  {"initial_aperture_mm", 0.236, 0.197, 25.4},
                  {"bottomhole_flowing_pressure_MPa", 1160.0, 1813.0, psi_MPa}};
  Files f{fixed, fixed};
  std::string a_si = "A,channel,30/50,5.3,1.20,2.04,1.82,52.7", b_si = "B,channel,30/50,15,1.10,2,1.8,36.6";
  std::string a_f = a_si, b_f = b_si;
  for (const Q& q : qs) {
    bool is_field = false;
    const wells::UnitQuantity* u = wells::unit_quantity_of(q.column, is_field);
    REQUIRE(u != nullptr);
    f.si += fmt::format(",{}", u->si_column);
    f.field += fmt::format(",{}", u->field_column);
    a_f += fmt::format(",{:g}", q.a);
    b_f += fmt::format(",{:g}", q.b);
    CHECK(u->field_to_si == doctest::Approx(q.field_to_si).epsilon(1e-13));  // the reader's own factor
    a_si += fmt::format(",{:.17g}", q.a * q.field_to_si);
    b_si += fmt::format(",{:.17g}", q.b * q.field_to_si);
  }
  f.si += "\n" + a_si + "\n" + b_si + "\n";
  f.field += "\n" + a_f + "\n" + b_f + "\n";
  return f;
}

void same(double a, double b, const std::string& what) {
  INFO(what << ": " << a << " vs " << b);
  CHECK(std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)));
}

}  // namespace

TEST_CASE("the same wells in SI and in field units give the same design to 1e-9 relative") {
  const Files f = files();
  const wells::WellFile si = wells::parse_wells(f.si, "si.csv");
  const wells::WellFile field = wells::parse_wells(f.field, "field.csv");
  REQUIRE(si.errors.empty());
  REQUIRE(field.errors.empty());
  REQUIRE(si.wells.size() == 2);
  REQUIRE(field.wells.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const design::Result a = design::design_well(table(), si.wells[i], {});
    const design::Result b = design::design_well(table(), field.wells[i], {});
    same(a.conditions.stress_Pa, b.conditions.stress_Pa, "sigma_eff");
    same(a.tau_star, b.tau_star, "tau*");
    same(a.K_star_m3, b.K_star_m3, "K*");
    same(a.band_lo, b.band_lo, "band_lo");
    same(a.band_hi, b.band_hi, "band_hi");
    same(a.tau_recommended, b.tau_recommended, "tau_rec");
    REQUIRE(a.pore_pressure_Pa.has_value());
    same(a.pore_pressure_Pa->lo, b.pore_pressure_Pa->lo, "pore pressure");
    REQUIRE(a.production.has_value());
    REQUIRE(b.production.has_value());
    same(a.production->half_length_m, b.production->half_length_m, "x_f");
    same(a.production->ratio, b.production->ratio, "production ratio");
    REQUIRE(a.cycles.size() == 2);
    REQUIRE(b.cycles.size() == 2);
    same(a.cycles[1].proppant_kg, b.cycles[1].proppant_kg, "proppant per cycle");
    CHECK(a.conditions.stress_Pa < si.wells[i].min_horizontal_stress_Pa);  // p_wf was used
    CHECK(field.wells[i].unit_echoes.size() == 9);
    CHECK(si.wells[i].unit_echoes.empty());
  }
}

TEST_CASE("a unit mix-up is refused with the unit the value would be plausible in") {
  const auto r = wells::parse_wells(
      "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh\nW,channel,7250,34,30/50\n", "w.csv");
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].message.find("did you mean min_horizontal_stress_psi?") != std::string::npos);
  CHECK(r.errors[0].message.find("7250 psi = 49.99 MPa") != std::string::npos);
  const auto g = wells::parse_wells(
      "id,type,min_horizontal_stress_psi,modulus_Mpsi,mesh\nW,channel,7250,34,30/50\n", "w.csv");
  REQUIRE(g.errors.size() == 1);  // 34 Mpsi = 234 GPa: GPa meant
  CHECK(g.errors[0].message.find("did you mean modulus_GPa?") != std::string::npos);
  const auto ok = wells::parse_wells(
      "id,type,min_horizontal_stress_psi,modulus_Mpsi,mesh\nW,channel,7250,4.93,30/50\n", "w.csv");
  REQUIRE(ok.wells.size() == 1);
  CHECK(ok.wells[0].min_horizontal_stress_Pa == doctest::Approx(7250 * units::psi));
  CHECK(ok.wells[0].unit_echoes[0] == "min_horizontal_stress_psi 7250 psi = 49.99 MPa");
}

TEST_CASE("one unit per quantity per file") {
  CHECK_THROWS_WITH_AS(
      wells::parse_wells("id,type,min_horizontal_stress_MPa,min_horizontal_stress_psi,modulus_GPa,mesh\n",
                         "w.csv"),
      doctest::Contains("give the same quantity in two units"), std::runtime_error);
}

TEST_CASE("the template reads back and designs, in both unit systems") {
  for (const bool field : {false, true}) {
    CAPTURE(field);
    const auto f = wells::parse_wells(wells::well_template(field), "template.csv");
    REQUIRE(f.errors.empty());
    REQUIRE(f.wells.size() == 1);
    CHECK(f.wells[0].min_horizontal_stress_Pa == doctest::Approx(52e6).epsilon(1e-3));
    CHECK_NOTHROW(design::design_well(table(), f.wells[0], {}));
  }
}
