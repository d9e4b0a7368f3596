// Well CSV reader: the shipped Shengli file, unit conversion, and one test per bad-input class.
#include <doctest/doctest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "model/units.hpp"
#include "wells/field_units.hpp"
#include "wells/wells.hpp"

using namespace chanfrac;
using chanfrac::wells::parse_wells;

namespace {

const std::string header = "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh";

/// The single error of a one-row file (fails the test if there is not exactly one).
wells::WellError only_error(const std::string& text) {
  const auto f = parse_wells(text, "w.csv");
  REQUIRE(f.wells.empty());
  REQUIRE(f.errors.size() == 1);
  return f.errors.front();
}

}  // namespace

TEST_CASE("shengli-a11.csv: seven wells, SI units, types as in the paper's Table 3") {
  const auto f = wells::read_wells(std::filesystem::path(CHANFRAC_SOURCE_DIR) / "data/wells/shengli-a11.csv");
  CHECK(f.errors.empty());
  REQUIRE(f.wells.size() == 7);
  int channel = 0;
  for (const auto& w : f.wells) {
    channel += w.conventional() ? 0 : 1;
    CHECK(w.mesh == "30/50");
    CHECK(w.modulus_Pa == doctest::Approx(34e9));
    CHECK(w.min_horizontal_stress_Pa >= 49e6);
    CHECK(w.min_horizontal_stress_Pa <= 56e6);
    CHECK_FALSE(w.concentration_kg_m2.has_value());  // the paper gives none: design must default
    REQUIRE(w.depth_top_m.has_value());
    CHECK(*w.depth_top_m < *w.depth_bottom_m);
    REQUIRE(w.permeability_m2.has_value());
    CHECK(*w.permeability_m2 > 1e-16);  // mD → m² conversion happened (1 mD ≈ 9.87e-16 m²)
    CHECK(*w.permeability_m2 < 1e-13);
    CHECK(w.line > 1);
    if (!w.conventional()) {
      REQUIRE(w.tau_pumped().has_value());
      CHECK(w.t_p_s.value() > 60.0);  // minutes → seconds
    } else {
      CHECK_FALSE(w.tau_pumped().has_value());
    }
  }
  CHECK(channel == 4);
}

TEST_CASE("shengli-a11.csv: reported lambda agrees with E/sigma (E = 34 GPa) within 2 %") {
  // The data README reads the paper's "34 MPa" as 34 GPa; Table 3's λ only fits that reading.
  const auto f = wells::read_wells(std::filesystem::path(CHANFRAC_SOURCE_DIR) / "data/wells/shengli-a11.csv");
  for (const auto& w : f.wells) {
    CAPTURE(w.id);
    REQUIRE(w.lambda_reported.has_value());
    const double lambda = w.modulus_Pa / w.min_horizontal_stress_Pa;
    CHECK(std::abs(lambda - *w.lambda_reported) / lambda < 0.02);
    // Reading E as 34 MPa would make λ a thousand times smaller: clearly not what the table reports.
    CHECK(std::abs(lambda / 1000.0 - *w.lambda_reported) / (lambda / 1000.0) > 0.5);
  }
}

TEST_CASE("shengli-a11.csv: reported tau matches t_p/t_f to the table's two decimals") {
  const auto f = wells::read_wells(std::filesystem::path(CHANFRAC_SOURCE_DIR) / "data/wells/shengli-a11.csv");
  for (const auto& w : f.wells) {
    if (w.conventional()) continue;
    CAPTURE(w.id);
    REQUIRE(w.tau_reported.has_value());
    CHECK(std::abs(*w.tau_pumped() - *w.tau_reported) <= 0.005 + 1e-12);
  }
}

TEST_CASE("unit conversions of optional columns") {
  const auto f = parse_wells(
      "id,type,min_horizontal_stress_MPa,modulus_GPa,mesh,t_p_min,t_f_min,pump_rate_m3_min,"
      "initial_aperture_mm,pillar_radius_mm,permeability_mD,concentration_kg_m2\n"
      "W,Channel,40,30,20/40,2,1.5,6,6,5,10,8\n",
      "w.csv");
  REQUIRE(f.errors.empty());
  REQUIRE(f.wells.size() == 1);
  const auto& w = f.wells[0];
  CHECK(w.fracturing_type == "channel");  // case-insensitive, normalised
  CHECK(w.min_horizontal_stress_Pa == doctest::Approx(40e6));
  CHECK(w.modulus_Pa == doctest::Approx(30e9));
  CHECK(*w.t_p_s == doctest::Approx(120.0));
  CHECK(*w.tau_pumped() == doctest::Approx(2.0 / 1.5));
  CHECK(*w.pump_rate_m3_per_s == doctest::Approx(0.1));
  CHECK(*w.initial_aperture_m == doctest::Approx(6e-3));
  CHECK(*w.pillar_radius_m == doctest::Approx(5e-3));
  CHECK(*w.permeability_m2 == doctest::Approx(10 * units::millidarcy));
  CHECK(*w.concentration_kg_m2 == doctest::Approx(8.0));
  CHECK(w.line == 2);
}

TEST_CASE("comments, blank lines, quotes, CRLF and column order are accepted") {
  const auto f = parse_wells(
      "# comment\r\n\r\nmesh,id,modulus_GPa,type,min_horizontal_stress_MPa\r\n"
      "\"30/50\",\"well, one\",34,conventional,50\r\n",
      "w.csv");
  REQUIRE(f.errors.empty());
  REQUIRE(f.wells.size() == 1);
  CHECK(f.wells[0].id == "well, one");
  CHECK(f.wells[0].line == 4);
  CHECK(f.wells[0].conventional());
}

TEST_CASE("bad input: missing required column throws naming file and column") {
  try {
    parse_wells("id,type,modulus_GPa,mesh\nW,channel,34,30/50\n", "w.csv");
    FAIL("expected an exception");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    CHECK(m.find("w.csv") != std::string::npos);
    CHECK(m.find("min_horizontal_stress_MPa") != std::string::npos);
  }
}

TEST_CASE("bad input: unknown column throws naming file, line and column") {
  try {
    parse_wells(header + ",sigma_psi\nW,channel,50,34,30/50,1\n", "w.csv");
    FAIL("expected an exception");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    CHECK(m.find("w.csv:1") != std::string::npos);
    CHECK(m.find("sigma_psi") != std::string::npos);
  }
}

TEST_CASE("bad input: duplicate column throws") {
  CHECK_THROWS_AS(parse_wells(header + ",mesh\nW,channel,50,34,30/50,30/50\n", "w.csv"), std::runtime_error);
}

TEST_CASE("bad input: non-number names file, line, column, value and range") {
  const auto e = only_error(header + "\nW,channel,fifty,34,30/50\n");
  CHECK(e.line == 2);
  CHECK(e.column == "min_horizontal_stress_MPa");
  CHECK(e.value == "fifty");
  CHECK(e.id == "W");
  CHECK(e.message.find("w.csv:2") != std::string::npos);
  CHECK(e.message.find("'fifty'") != std::string::npos);
  CHECK(e.message.find("> 0") != std::string::npos);
}

TEST_CASE("bad input: negative or zero stress") {
  for (const char* v : {"-3", "0"}) {
    const auto e = only_error(header + "\nW,channel," + v + ",34,30/50\n");
    CHECK(e.column == "min_horizontal_stress_MPa");
    CHECK(e.value == v);
    CHECK(e.message.find("out of range (allowed: > 0)") != std::string::npos);
  }
}

TEST_CASE("bad input: tau outside (0, 3.66), reported or from t_p/t_f") {
  const auto e = only_error(header + ",tau_reported\nW,channel,50,34,30/50,3.7\n");
  CHECK(e.column == "tau_reported");
  CHECK(e.message.find("(0, 3.6") != std::string::npos);
  const auto e2 = only_error(header + ",t_p_min,t_f_min\nW,channel,50,34,30/50,4,1\n");
  CHECK(e2.column == "t_p_min/t_f_min");
  CHECK(e2.value == "4");
  // a lone pulse time is also rejected
  const auto e3 = only_error(header + ",t_p_min\nW,channel,50,34,30/50,2\n");
  CHECK(e3.column == "t_f_min");
}

TEST_CASE("bad input: porosity outside (0, 1)") {
  for (const char* v : {"0", "1", "10.2", "-0.1"}) {
    const auto e = only_error(header + ",porosity_lo_fraction\nW,channel,50,34,30/50," + v + "\n");
    CHECK(e.column == "porosity_lo_fraction");
    CHECK(e.message.find("(0, 1)") != std::string::npos);
  }
  const auto e =
      only_error(header + ",porosity_lo_fraction,porosity_hi_fraction\nW,channel,50,34,30/50,0.2,0.1\n");
  CHECK(e.column == "porosity_hi_fraction");
}

TEST_CASE("bad input: unknown mesh lists the allowed ones") {
  const auto e = only_error(header + "\nW,channel,50,34,16/30\n");
  CHECK(e.column == "mesh");
  CHECK(e.value == "16/30");
  CHECK(e.message.find("40/70, 30/50, 20/40") != std::string::npos);
}

TEST_CASE("bad input: unknown fracturing type, empty required cell, wrong cell count") {
  CHECK(only_error(header + "\nW,hybrid,50,34,30/50\n").column == "type");
  CHECK(only_error(header + "\nW,channel,,34,30/50\n").message.find("required value is empty") !=
        std::string::npos);
  CHECK(only_error(header + "\nW,channel,50,34\n").message.find("expected 5 cells") != std::string::npos);
}

TEST_CASE("bad input: both pillar radius and pulse period") {
  CHECK(only_error(header + ",pillar_radius_mm,pulse_period_min\nW,channel,50,34,30/50,5,4\n").column ==
        "pulse_period_min");
}

TEST_CASE("multi-well file: good wells are kept, every bad one is listed with its line") {
  const auto f = parse_wells(header +
                                 "\nA,channel,50,34,30/50\nB,channel,-1,34,30/50\nC,channel,50,34,30/50\n"
                                 "D,channel,50,abc,99/99\n",
                             "w.csv");
  REQUIRE(f.wells.size() == 2);
  CHECK(f.wells[0].id == "A");
  CHECK(f.wells[1].id == "C");
  REQUIRE(f.errors.size() == 3);  // B once, D twice (modulus and mesh)
  CHECK(f.errors[0].line == 3);
  CHECK(f.errors[1].line == 5);
  CHECK(f.errors[2].line == 5);
}

TEST_CASE("missing file and empty file throw") {
  CHECK_THROWS_AS(wells::read_wells("/nonexistent/wells.csv"), std::runtime_error);
  CHECK_THROWS_AS(parse_wells("# only a comment\n", "w.csv"), std::runtime_error);
}

TEST_CASE("every documented column is accepted in a header") {
  // Issue 18: a quantity's SI and field-unit columns may not share a file, so one header per system.
  // Issue 19: a header without rows is refused, so each header carries one row: the five required cells
  // (stress and modulus in the system's unit), every optional one empty.
  for (const bool field : {false, true}) {
    std::string h;
    std::string row;
    for (const auto& c : wells::well_columns()) {
      bool is_field = false;
      const auto* q = wells::unit_quantity_of(c.name, is_field);
      if (q && is_field != field) continue;
      const std::string name(c.name);
      const std::string cell = name == "id"                          ? "W"
                               : name == "type"                      ? "channel"
                               : name == "mesh"                      ? "30/50"
                               : name == "min_horizontal_stress_MPa" ? "50"
                               : name == "min_horizontal_stress_psi" ? "7250"
                               : name == "modulus_GPa"               ? "34"
                               : name == "modulus_Mpsi"              ? "4.93"
                                                                     : "";
      if (!h.empty()) {
        h += ',';
        row += ',';
      }
      h += name;
      row += cell;
    }
    CAPTURE(h);
    const auto f = parse_wells(h + "\n" + row + "\n", "w.csv");
    CHECK(f.wells.size() == 1);
    CHECK(f.errors.empty());
  }
}

// Issue 19 item 9: the well reader's remaining holes, one test each.
namespace {

std::string throws_message(const std::string& text) {
  try {
    (void)parse_wells(text, "w.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  FAIL("parse_wells accepted the file");
  return {};
}

std::filesystem::path scratch_file(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("chanfrac_test_wells_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST_CASE("whole-file problems each have their own message") {
  CHECK(throws_message("").find("the file is empty") != std::string::npos);
  CHECK(throws_message("# a comment\n\n# another\n").find("only comments and blank lines") !=
        std::string::npos);
  CHECK(throws_message(header + "\rA,channel,50,34,30/50\r").find("CR-only line endings") !=
        std::string::npos);
  CHECK(throws_message(header + "\n").find("header line but no well rows") != std::string::npos);
  const std::string joined = throws_message(header + "\nA,channel,50,34,30/50\n\xEF\xBB\xBF" + header + "\n");
  CHECK(joined.find("w.csv:3") != std::string::npos);
  CHECK(joined.find("byte-order mark") != std::string::npos);
  // The first line's BOM is still fine.
  CHECK(parse_wells("\xEF\xBB\xBF" + header + "\nA,channel,50,34,30/50\n", "w.csv").wells.size() == 1);
}

TEST_CASE("a directory and an over-large file are refused before they are read whole") {
  const auto dir = scratch_file("a_directory");
  std::filesystem::create_directories(dir);
  try {
    (void)wells::read_wells(dir);
    FAIL("accepted a directory");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("is a directory") != std::string::npos);
  }
  const auto big = scratch_file("big.csv");
  {
    std::ofstream out(big, std::ios::binary);
    out << header << "\n";
    const std::string row = "A,channel,50,34,30/50\n";
    for (std::size_t n = 0; n <= wells::max_well_file_bytes / row.size(); ++n) out << row;
  }
  try {
    (void)wells::read_wells(big);
    FAIL("accepted an over-large file");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("larger than 16 MiB") != std::string::npos);
  }
  std::filesystem::remove(big);
  if (std::filesystem::exists("/dev/zero"))
    CHECK_THROWS_AS(wells::read_wells("/dev/zero"), std::runtime_error);
}

TEST_CASE("a value too large for SI names its column") {
  const auto e = only_error(header + "\nA,channel,1e303,34,30/50\n");
  CHECK(e.column == "min_horizontal_stress_MPa");
  CHECK(e.message.find("too large") != std::string::npos);
}

TEST_CASE("a field value that underflows in SI gets the conversion error only, not also a plausibility one") {
  // 5e-324 psi is 0 in MPa: refused once by the cell's own check, and the plausibility pass reuses that
  // verdict instead of judging the value again.
  const auto e =
      only_error("id,type,min_horizontal_stress_psi,modulus_GPa,mesh\nA,channel,5e-324,34,30/50\n");
  CHECK(e.column == "min_horizontal_stress_psi");
  CHECK(e.message.find("too large or too small") != std::string::npos);
}

TEST_CASE("doubled signs, fractional counts and duplicate ids are refused") {
  const auto sign = only_error(header + ",poisson_ratio\nA,channel,50,34,30/50,+-0.2\n");
  CHECK(sign.column == "poisson_ratio");
  CHECK(sign.message.find("not a number") != std::string::npos);
  const auto perf = only_error(header + ",perforations\nA,channel,50,34,30/50,2.5\n");
  CHECK(perf.column == "perforations");
  CHECK(perf.message.find("whole number") != std::string::npos);
  const auto f = parse_wells(
      header + "\nA,channel,50,34,30/50\nB,channel,50,34,30/50\nA,channel,51,34,30/50\n", "w.csv");
  REQUIRE(f.wells.size() == 2);
  REQUIRE(f.errors.size() == 1);
  CHECK(f.errors[0].line == 4);
  CHECK(f.errors[0].message.find("duplicate id (first on line 2)") != std::string::npos);
}

TEST_CASE("a row that is not UTF-8 is rejected at its line; a header that is not, stops the file") {
  const auto f = parse_wells(header + "\nA1,channel,40,30,20/40\nB\xFF\xFE,channel,40,30,20/40\n", "w.csv");
  REQUIRE(f.wells.size() == 1);
  REQUIRE(f.errors.size() == 1);
  CHECK(f.errors[0].line == 3);
  CHECK(f.errors[0].message ==
        "w.csv:3: invalid UTF-8 at byte 2 of the line (the well file must be UTF-8 text)");
  CHECK_THROWS_WITH_AS(parse_wells("id\xC3,type\n", "w.csv"), "w.csv:1: invalid UTF-8 at byte 3 of the line",
                       std::runtime_error);
  // Valid multi-byte text passes.
  CHECK(parse_wells(header + "\n\xE8\x83\x9C\xE5\x88\xA9,channel,40,30,20/40\n", "w.csv").wells.size() == 1);
}
