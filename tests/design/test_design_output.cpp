// The JSON and CSV of a design run (design/design_output.hpp) and the companion-table search
// (design/companion_table.hpp): closed-form checks on a synthetic table, no binary.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "design/companion_table.hpp"
#include "design/cycles.hpp"
#include "design/design.hpp"
#include "design/design_output.hpp"
#include "design/design_text.hpp"
#include "model/units.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/table_io.hpp"
#include "text/number.hpp"

using namespace chanfrac;
namespace fs = std::filesystem;

namespace {

design::DesignedWell designed(const wells::Well& w) {
  static const surrogate::Surrogate s(
      testing::make_synthetic_table(testing::small_axes(), testing::plausible_response));
  return {&w, design::design_well(s, w, design::Options{})};
}

wells::Well well(const std::string& id) {
  wells::Well w{};
  w.id = id;
  w.line = 2;
  w.fracturing_type = "channel";
  w.mesh = "20/40";
  w.min_horizontal_stress_Pa = 40e6;
  w.modulus_Pa = 32e9;
  return w;
}

}  // namespace

TEST_CASE("design JSON: versioned header, the design's numbers, rejected rows; valid for any bytes") {
  const wells::Well w = well("A1");
  design::DesignRun run{
      "t.h5", 0.9, {designed(w)}, {{5, "B\xFF", "w.csv:5: bad \xC3", "mesh", "2\xB0/40"}}, "rule"};
  const nlohmann::json doc = nlohmann::json::parse(design::design_json(run));
  CHECK(doc.at("schema_version") == design::design_json_schema_version);
  CHECK(doc.at("chanfrac_version").is_string());
  CHECK(doc.at("table") == "t.h5");
  const auto& j = doc.at("wells").at(0);
  const design::Result& r = run.designed[0].result;
  CHECK(j.at("id") == "A1");
  CHECK(j.at("tau_star").get<double>() == r.tau_star);  // round trip: the same double
  CHECK(j.at("K_star_um2_cm").get<double>() == units::um2_cm_from_m3(r.K_star_m3));
  CHECK(j.at("sigma_MPa").get<double>() == 40.0);
  CHECK(j.at("curve").size() == r.curve.size());
  CHECK(j.at("pumped_in_band").is_null());
  const auto& x = doc.at("rejected").at(0);
  CHECK(x.at("line") == 5);
  CHECK(x.at("id") == "B\xEF\xBF\xBD");  // U+FFFD for the byte that is not UTF-8
}

TEST_CASE("design CSV: one header and one row per designed well, tau* as in the JSON") {
  const wells::Well a = well("A1"), b = well("with,comma");
  const design::DesignRun run{"t.h5", 0.9, {designed(a), designed(b)}, {}, "rule"};
  const std::string csv = design::design_csv(run);
  CHECK(csv.rfind("id,type,line,mesh,", 0) == 0);
  std::size_t rows = 0;
  for (char ch : csv) rows += ch == '\n';
  CHECK(rows == 3);
  CHECK(csv.find("\n\"with,comma\",channel,2,20/40,") != std::string::npos);
}

TEST_CASE("companion table: T-<mesh>.h5 beside T.h5, or back from a per-mesh table to its siblings") {
  const surrogate::Table t = testing::make_synthetic_table(testing::tiny_axes(), testing::plausible_response);
  REQUIRE_FALSE(t.axes.has_mesh("40/70"));
  CHECK(design::companion_table_candidates("d/x.h5", t, "40/70") == std::vector<fs::path>{"d/x-40-70.h5"});
  CHECK(design::companion_table_candidates("d/x-30-50.h5", t, "40/70") ==
        std::vector<fs::path>{"d/x-30-50-40-70.h5", "d/x.h5", "d/x-40-70.h5"});
  CHECK(design::companion_table_candidates("d/x.h5", t, "20/40").empty());
  CHECK(design::companion_table_candidates("d/x.h5", t, "").empty());
  // Only a file that exists, reads and holds the mesh is the answer.
  const fs::path dir = fs::temp_directory_path() / ("chanfrac_companion_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CHECK_FALSE(design::companion_table(dir / "x.h5", t, "40/70"));
  std::ofstream(dir / "x-40-70.h5") << "not a table";
  CHECK_FALSE(design::companion_table(dir / "x.h5", t, "40/70"));
  surrogate::write_table(dir / "x-40-70.h5", t);  // a table, but without 40/70
  CHECK_FALSE(design::companion_table(dir / "x.h5", t, "40/70"));
  surrogate::write_table(dir / "x-40-70.h5",
                         testing::make_synthetic_table(testing::small_axes(), testing::plausible_response));
  CHECK(design::companion_table(dir / "x.h5", t, "40/70") == dir / "x-40-70.h5");
  fs::remove_all(dir);
}

namespace {

/// A channel well with pulse times and a pump-rate range (pump cycles), depth and pressure coefficient
/// (pore-pressure warning), permeability, proppant volume and pay zone (x_f estimated), no concentration.
wells::Well pumped_well(const std::string& id) {
  wells::Well w = well(id);
  w.t_p_s = 2.04 * 60.0, w.t_f_s = 1.82 * 60.0;
  w.pump_rate_lo_m3_per_s = 5.0 / 60.0, w.pump_rate_hi_m3_per_s = 6.0 / 60.0;
  w.depth_top_m = 3600.0, w.depth_bottom_m = 3700.0;
  w.pressure_coefficient_lo_g_cm3 = w.pressure_coefficient_hi_g_cm3 = 1.48;  // 53 MPa ≥ 40 MPa: warned
  w.permeability_m2 = 5.3 * units::millidarcy;
  w.proppant_volume_m3 = 52.7, w.pay_zone_m = 23.9;
  return w;
}

design::DesignedWell designed_in(const wells::Well& w, bool field) {
  static const surrogate::Surrogate s(
      testing::make_synthetic_table(testing::small_axes(), testing::plausible_response));
  design::Options o;
  o.units = design::OutUnits{field};
  return {&w, design::design_well(s, w, o)};
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::size_t nl; (nl = s.find('\n', at)) != std::string::npos; at = nl + 1)
    out.push_back(s.substr(at, nl - at));
  return out;
}

}  // namespace

TEST_CASE("pump stage rows: text, JSON pump_stages and --format stages print design::pump_stages") {
  const wells::Well w = pumped_well("P1");
  design::DesignRun run{"t.h5", 0.9, {designed_in(w, false)}, {}, "rule"};
  const auto stages = design::pump_stages(run.designed[0].result.cycles);
  REQUIRE(stages.size() == 4);
  const nlohmann::json doc = nlohmann::json::parse(design::design_json(run));
  const auto& js = doc.at("wells").at(0).at("pump_stages");
  REQUIRE(js.size() == 4);
  const auto csv = lines_of(design::design_stages_csv(run));
  REQUIRE(csv.size() == 5);
  CHECK(csv[0] == "id,cycle,tau,pulse,minutes,volume_m3,volume_bbl,proppant_kg,proppant_lb");
  const std::string text = design::design_text(run, "t.h5");
  for (std::size_t i = 0; i < 4; ++i) {
    const design::PumpStage& s = stages[i];
    CAPTURE(i);
    CHECK(js[i].at("cycle") == s.cycle);
    CHECK(js[i].at("pulse") == s.pulse);
    CHECK(js[i].at("minutes").get<double>() == s.duration_s / units::minute);
    CHECK(js[i].at("volume_m3").get<double>() == s.volume_m3);
    CHECK(js[i].at("volume_bbl").get<double>() == s.volume_m3 / units::barrel);
    CHECK(js[i].at("proppant_kg").get<double>() == s.proppant_kg);
    CHECK(js[i].at("proppant_lb").get<double>() == s.proppant_kg / units::pound);
    CHECK(csv[i + 1].rfind(
              fmt::format("P1,{},{},{},{},{},", s.cycle, s.tau, s.pulse, s.duration_s / 60.0, s.volume_m3),
              0) == 0);
    CHECK(text.find(fmt::format("{:<9} {:>7.2f} {:>8.2f} {:>8.1f} {:>12.0f} {:>12.0f}\n", s.pulse,
                                s.duration_s / 60.0, s.volume_m3, s.volume_m3 / units::barrel, s.proppant_kg,
                                s.proppant_kg / units::pound)) != std::string::npos);
  }
}

TEST_CASE("F_CD, folds and the conventional reference in CSV, JSON and text") {
  const wells::Well w = pumped_well("P1");
  design::DesignRun run{"t.h5", 0.9, {designed_in(w, false)}, {}, "rule"};
  const design::ProductionEstimate& e = *run.designed[0].result.production;
  const nlohmann::json doc = nlohmann::json::parse(design::design_json(run));
  CHECK(doc.at("conventional_reference") == "analytical fallback");
  run.table_has_conventional = true;
  CHECK(nlohmann::json::parse(design::design_json(run)).at("conventional_reference") == "table");
  CHECK(design::design_text(run, "t.h5").find("conventional reference: the table's") != std::string::npos);
  const auto csv = lines_of(design::design_csv(run));
  REQUIRE(csv.size() == 2);
  CHECK(csv[0].find(",F_CD,F_CD_conventional,folds_of_increase,folds_of_increase_conventional,"
                    "production_ratio_channel_over_conventional,") != std::string::npos);
  CHECK(csv[1].find(fmt::format(",{},{},{},{},{},analytical fallback,", e.reference()->fcd,
                                e.conventional_point.fcd, e.reference()->folds, e.conventional_point.folds,
                                e.ratio)) != std::string::npos);
}

TEST_CASE("--units field: no SI number left in the design's prose, every field name in field units") {
  const wells::Well w = pumped_well("P1");
  const design::DesignedWell si = designed_in(w, false), field = designed_in(w, true);
  // The same design; only the words differ.
  CHECK(si.result.tau_star == field.result.tau_star);
  CHECK(si.result.cycles[1].proppant_kg == field.result.cycles[1].proppant_kg);
  const design::Result& r = field.result;
  CHECK(r.cycle_assumptions.find("bbl/min") != std::string::npos);
  CHECK(r.cycle_assumptions.find(" in (") != std::string::npos);
  CHECK(r.cycle_assumptions.find("lb/gal") != std::string::npos);
  CHECK(r.production->half_length_basis.find(" bbl ") != std::string::npos);
  CHECK(r.production->half_length_basis.find(" ft,") != std::string::npos);
  CHECK(si.result.production->half_length_basis.find(" m3 ") != std::string::npos);
  // The numbers are converted, not only the unit names: the pore pressure in psi, the depth in ft.
  REQUIRE(r.pore_pressure_Pa);
  const std::string pore = text::significant(units::psi_from_Pa(r.pore_pressure_Pa->lo), 4) +
                           " psi (pressure coefficient x g x mid-depth " +
                           text::significant(3650.0 / units::foot, 5) + " ft)";
  CHECK(std::any_of(r.warnings.begin(), r.warnings.end(),
                    [&pore](const std::string& m) { return m.find(pore) != std::string::npos; }));
  design::DesignRun run{"t.h5", 0.9, {field}, {}, "rule"};
  run.units = design::OutUnits{true};
  // Text: every line but the stress basis (which echoes the table's MPa in parentheses) is SI-free.
  for (const std::string& line : lines_of(design::design_text(run, "t.h5"))) {
    CAPTURE(line);
    if (line.find("table read at") != std::string::npos) {
      CHECK(line.find("psi (") != std::string::npos);
      continue;
    }
    for (const char* si_unit : {" MPa", " GPa", "kg/m", " mm", " m3", "m3/min"}) {
      if (line.find("   cycle ") != std::string::npos || line.find("     cycle ") != std::string::npos)
        continue;  // the stage table's header gives both units by design
      CHECK(line.find(si_unit) == std::string::npos);
    }
  }
  // JSON: every dimensional name in field units, prose without MPa but in the stress basis.
  const nlohmann::json j = nlohmann::json::parse(design::design_json(run)).at("wells").at(0);
  CHECK(j.contains("sigma_psi"));
  CHECK(j.contains("E_Mpsi"));
  CHECK(j.at("production").contains("conventional_areal_mass_lb_ft2"));
  for (const auto& m : j.at("warnings")) CHECK(m.get<std::string>().find("MPa") == std::string::npos);
  CHECK(j.at("pump_cycle_assumptions").get<std::string>().find("m3") == std::string::npos);
}
