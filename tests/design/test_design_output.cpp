// The JSON and CSV of a design run (design/design_output.hpp) and the companion-table search
// (design/companion_table.hpp): closed-form checks on a synthetic table, no binary.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "design/companion_table.hpp"
#include "design/design.hpp"
#include "design/design_output.hpp"
#include "model/units.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/table_io.hpp"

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
