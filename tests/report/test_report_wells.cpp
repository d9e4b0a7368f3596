// The report's per-well parts beyond the summary (issue 18): the tornado of the factors the engineer
// controls (τ, mesh, c) per well, each K the design's own evaluation, sorted largest first in the table
// and in the drawn bars; the pump schedule as stage rows (design::pump_stages, both units); the
// conventional reference named; field units in the well prose of the page.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "design/cycles.hpp"
#include "design/design.hpp"
#include "model/units.hpp"
#include "report/report.hpp"
#include "report_checks.hpp"
#include "report_setup.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/interpolator.hpp"
#include "text/number.hpp"

namespace fs = std::filesystem;
using namespace chanfrac;
using report_checks::fresh_dir;
using report_checks::quick_options;
using report_checks::slurp;

namespace {

const surrogate::Surrogate& table() {
  static const surrogate::Surrogate s(
      testing::make_synthetic_table(report_checks::report_axes(), report_checks::peaked_response));
  return s;
}

/// The channel well with a pump-rate range (pump cycles) and no depth data; c = 8 kg/m² (inside the
/// table's 6–10, so both ends of the c rows move).
wells::Well pumped_well() {
  wells::Well w = report_checks::channel_well("W-pump");
  w.pump_rate_lo_m3_per_s = 5.0 / 60.0;
  w.pump_rate_hi_m3_per_s = 6.0 / 60.0;
  return w;
}

}  // namespace

TEST_CASE("per-well tornado: τ, mesh and c around τ_rec, K by design::evaluate_at, sorted largest first") {
  const std::vector<wells::Well> wells{pumped_well()};
  const fs::path dir = fresh_dir("wells_tornado");
  const report::Summary sum = report::write_report(table(), wells, dir, quick_options(0));
  REQUIRE(sum.wells.size() == 1);
  REQUIRE(sum.wells[0].result);
  const design::Result& r = *sum.wells[0].result;
  REQUIRE(sum.well_tornado.size() == 1);
  const report::WellTornado& t = sum.well_tornado[0];
  CHECK(t.well == "W-pump");
  CHECK(t.tau_recommended == r.tau_recommended);
  // Two τ rows, one mesh row, two c rows; never the well's σ or E (not the engineer's choice).
  std::multiset<std::string> factors;
  for (const auto& row : t.rows) factors.insert(row.factor);
  CHECK(factors == std::multiset<std::string>{"τ", "τ", "mesh", "c", "c"});
  const design::Options o{};
  for (const auto& row : t.rows) {
    CAPTURE(row.factor);
    CAPTURE(row.step);
    CHECK(row.K_base_m3 == r.at_recommended.k.K);
    design::Conditions lo = r.conditions, hi = r.conditions;
    double tau_lo = r.tau_recommended, tau_hi = r.tau_recommended;
    if (row.factor == "τ") {
      tau_lo = row.low_value, tau_hi = row.high_value;
    } else if (row.factor == "c") {
      lo.concentration_kg_m2 = row.low_value, hi.concentration_kg_m2 = row.high_value;
    } else {
      lo.mesh = row.low_text, hi.mesh = row.high_text;
      CHECK(row.low_text == "40/70");  // the table's meshes either side of 30/50
      CHECK(row.high_text == "20/40");
    }
    CHECK(row.K_low_m3 == doctest::Approx(design::evaluate_at(table(), lo, tau_lo, o).k.K).epsilon(1e-12));
    CHECK(row.K_high_m3 == doctest::Approx(design::evaluate_at(table(), hi, tau_hi, o).k.K).epsilon(1e-12));
    if (row.step == "±10 %" && row.factor == "c") {
      CHECK(row.low_value == doctest::Approx(7.2));
      CHECK(row.high_value == doctest::Approx(8.8));
    }
  }
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    CHECK(report::well_tornado_effect(t.rows[i - 1]) >= report::well_tornado_effect(t.rows[i]));
  }
  // The drawn bars in the same order, and the figure is on the page with its table.
  const std::vector<std::string> labels = report_checks::first_ytics(slurp(dir / "wells_tornado.gp"));
  REQUIRE(labels.size() == t.rows.size());
  for (std::size_t i = 0; i < labels.size(); ++i) CHECK(labels[i] == t.rows[i].factor + " " + t.rows[i].step);
  const std::string html = slurp(dir / "index.html");
  CHECK(html.find("<figure id=\"wells_tornado\">") != std::string::npos);
  CHECK(html.find("class=\"tornado-wells\"") != std::string::npos);
  // The summary's reasons name the largest control.
  CHECK(html.find(fmt::format("Largest control at τ_rec: <b>{} {}</b>", t.rows[0].factor, t.rows[0].step)) !=
        std::string::npos);
}

TEST_CASE("the page's pump schedule: every stage row of design::pump_stages, in both units") {
  const std::vector<wells::Well> wells{pumped_well()};
  const fs::path dir = fresh_dir("wells_schedule");
  const report::Summary sum = report::write_report(table(), wells, dir, quick_options(0));
  REQUIRE(sum.wells[0].result);
  const auto stages = design::pump_stages(sum.wells[0].result->cycles);
  REQUIRE(stages.size() == 4);  // pumped and recommended, each a proppant and a clean pulse
  const std::string html = slurp(dir / "index.html");
  const auto at = html.find("<table class=\"stages\">");
  REQUIRE(at != std::string::npos);
  const std::string tab = html.substr(at, html.find("</table>", at) - at);
  for (const auto& s : stages) {
    CAPTURE(s.cycle);
    CAPTURE(s.pulse);
    const std::string cells =
        fmt::format("<td>{}</td><td>{:.2f}</td><td>{:.2f}</td><td>{:.1f}</td><td>{:.0f}</td><td>{:.0f}</td>",
                    s.pulse, s.duration_s / 60.0, s.volume_m3, s.volume_m3 / units::barrel, s.proppant_kg,
                    s.proppant_kg / units::pound);
    CHECK(tab.find(cells) != std::string::npos);
  }
  CHECK(tab.find("volume [bbl]") != std::string::npos);
  CHECK(tab.find("proppant [lb]") != std::string::npos);
  CHECK(html.find("href=\"#schedule\"") != std::string::npos);
  // The synthetic table has no conventional reference: the page says so once for the run.
  CHECK_FALSE(sum.table_has_conventional);
  CHECK(html.find("<b>Conventional reference</b>: none in this table") != std::string::npos);
}

TEST_CASE("--units field: the wells' prose on the page in psi, lb/ft², ft, bbl and in") {
  wells::Well w = pumped_well();
  w.concentration_kg_m2.reset();  // the default-concentration caveat
  w.depth_top_m = 3500.0, w.depth_bottom_m = 3600.0;
  w.pressure_coefficient_lo_g_cm3 = w.pressure_coefficient_hi_g_cm3 = 1.5;  // 52 MPa ≥ 45 MPa: warned
  w.permeability_m2 = 10.0 * units::millidarcy;
  w.proppant_volume_m3 = 50.0, w.pay_zone_m = 30.0;  // x_f estimated
  const std::vector<wells::Well> wells{w};
  report::Options o = quick_options(0);
  o.units = design::OutUnits{true};
  const fs::path dir = fresh_dir("wells_field");
  const report::Summary sum = report::write_report(table(), wells, dir, o);
  const std::string html = slurp(dir / "index.html");
  const auto at = html.find("<ul class=\"reasons\">");
  REQUIRE(at != std::string::npos);
  const std::string reasons = html.substr(at, html.find("</ul>", at) - at);
  CAPTURE(reasons);
  CHECK(reasons.find(fmt::format("sigma_hmin = {} psi", text::significant(units::psi_from_Pa(45e6), 4))) !=
        std::string::npos);
  CHECK(reasons.find("implied pore pressure") != std::string::npos);
  // The only MPa left is the stress basis's echo of the table's own unit, in parentheses.
  std::size_t mpa = 0;
  for (auto p = reasons.find("MPa"); p != std::string::npos; p = reasons.find("MPa", p + 1)) ++mpa;
  CHECK(mpa == 1);
  CHECK(reasons.find("(45 MPa;") != std::string::npos);
  const std::string schedule = html.substr(html.find("<table class=\"stages\">"));
  CHECK(schedule.find("bbl/min") != std::string::npos);
  CHECK(schedule.find("m3/min") == std::string::npos);
  CHECK(html.find("default c = 1.639 lb/ft²") != std::string::npos);
  const auto tornado = html.find("class=\"tornado-wells\"");
  REQUIRE(tornado != std::string::npos);
  const std::string ttab = html.substr(tornado, html.find("</table>", tornado) - tornado);
  CHECK(ttab.find("lb/ft²") != std::string::npos);
  CHECK(ttab.find("kg/m²") == std::string::npos);
  CHECK(ttab.find("[mD·ft]") != std::string::npos);
  CHECK(sum.wells[0].result->production->half_length_basis.find(" bbl ") != std::string::npos);
}
