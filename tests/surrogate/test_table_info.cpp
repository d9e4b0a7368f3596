// The table summary and its JSON (surrogate/table_info.hpp) on a synthetic table: ranges over the valid
// nodes in display units, the document header, provenance text that is not UTF-8.
#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/synthetic_table.hpp"
#include "surrogate/table_info.hpp"

using namespace chanfrac;
using namespace chanfrac::surrogate;

TEST_CASE("summary: valid nodes, seeds and field ranges in display units") {
  Table t = testing::make_synthetic_table(
      testing::tiny_axes(), [](Field f, const Mesh&, double, double, double tau, double sigma) {
        return f == Field::channel_aperture ? 1e-3 * tau * (1.0 - sigma / 100e6) : 0.3;
      });
  t.valid[0] = 0;
  const Summary s = summarise(t);
  CHECK(s.nodes == t.axes.size());
  CHECK(s.valid == t.axes.size() - 1);
  CHECK(s.seeds_min == 1);
  CHECK(s.seeds_total == static_cast<long long>(s.valid));
  const FieldStats& ap = s.fields[static_cast<std::size_t>(Field::channel_aperture)];
  CHECK(field_display(Field::channel_aperture).units == "mm");
  CHECK(ap.max == doctest::Approx(1.0 * 2.5 * 0.9));  // τ 2.5, σ 10 MPa, in mm
  CHECK(ap.min == doctest::Approx(1.0 * 0.3 * 0.4));
}

TEST_CASE("table info JSON: versioned document, the table's own schema apart, always valid UTF-8") {
  Table t = testing::make_synthetic_table(testing::tiny_axes(), testing::plausible_response);
  t.provenance.rock_model = "bonded \xFF";
  const nlohmann::json j = nlohmann::json::parse(table_info_json("x.h5", t, summarise(t)));
  CHECK(j.at("schema_version") == table_info_schema_version);
  CHECK(j.at("table_schema_version") == schema_version);
  CHECK(j.at("chanfrac_version").is_string());
  CHECK(j.at("nodes") == t.axes.size());
  CHECK(j.at("axes").at("stress_MPa").at(0).get<double>() == 10.0);
  CHECK(j.at("axes").at("mesh").at(1).at("d_ave_mm").get<double>() == doctest::Approx(0.63));
  CHECK(j.at("rock_model") == "bonded \xEF\xBF\xBD");
}
