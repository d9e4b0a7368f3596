// The report as a design deliverable (issue 18): the first table lists every well with τ_rec and the
// intervals of the design's own Result, the page order (answer, contents, comparison, figures,
// provenance), the tornado sorted by effect, log K axes, seed-spread error bars, field units, the
// "differs from the paper" rows computed from the table, and the shipped default-grid.h5 not stopping.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "design/design.hpp"
#include "design/design_text.hpp"
#include "design/uncertainty.hpp"
#include "model/conductivity.hpp"
#include "model/units.hpp"
#include "report/figure.hpp"
#include "report/html_text.hpp"
#include "report/plot.hpp"
#include "report/report.hpp"
#include "report_checks.hpp"
#include "report_setup.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/interpolator.hpp"
#include "surrogate/table_io.hpp"
#include "wells/wells.hpp"

namespace fs = std::filesystem;
using namespace chanfrac;
using report_checks::exact_query;
using report_checks::first_ytics;
using report_checks::fresh_dir;
using report_checks::quick_options;
using report_checks::read_csv;
using report_checks::slurp;

namespace {

/// peaked_response with the channel aperture falling as (5 MPa/σ)² more: K then spans more than two
/// decades over 5–55 MPa (the log-axis case). Invented numbers.
double steep_response(surrogate::Field f, const surrogate::Mesh& m, double c, double E, double tau,
                      double sigma) {
  const double v = report_checks::peaked_response(f, m, c, E, tau, sigma);
  return f == surrogate::Field::channel_aperture ? v * std::pow(5e6 / sigma, 2.0) : v;
}

/// The steep table with two seeds per node and a seed spread: 0.01 on porosity, 3 % on the channel
/// aperture (invented, for the intervals and error bars).
surrogate::Table spread_table() {
  surrogate::Table t = testing::make_synthetic_table(report_checks::report_axes(), steep_response);
  const auto phi = static_cast<int>(surrogate::Field::porosity);
  const auto w = static_cast<int>(surrogate::Field::channel_aperture);
  for (std::size_t k = 0; k < t.seeds.size(); ++k) {
    t.seeds[k] = 2;
    t.spread[phi][k] = 0.01;
    t.spread[w][k] = 0.03 * t.values[w][k];
  }
  return t;
}

std::vector<wells::Well> test_wells() {
  std::vector<wells::Well> w{report_checks::channel_well("W-chan")};
  w[0].permeability_m2 = 10.0 * units::millidarcy;
  w[0].half_length_m = 100.0;
  w.push_back(w[0]);
  w[1].id = "W-conv";
  w[1].fracturing_type = "conventional";
  w[1].min_horizontal_stress_Pa = 30e6;
  w[1].t_p_s.reset();
  w[1].t_f_s.reset();
  w.push_back(w[0]);
  w[2].id = "W-out";
  w[2].min_horizontal_stress_Pa = 80e6;  // beyond the table's 55 MPa
  return w;
}

std::string row_of(const std::string& html, const std::string& id) {
  const auto at = html.find("id=\"well-" + id + "\"");
  if (at == std::string::npos) return {};
  return html.substr(at, html.find("</tr>", at) - at);
}

}  // namespace

TEST_CASE("the report opens on every well's design with τ_rec and its interval; tornado sorted; error bars") {
  const surrogate::Surrogate s(spread_table());
  const auto wells = test_wells();
  report::Options o = quick_options(10);
  const fs::path dir = fresh_dir("design_summary");
  const report::Summary sum = report::write_report(s, wells, dir, o);
  const std::string html = slurp(dir / "index.html");

  // Every well has a row; the designed ones carry the design's own Result (the same as design_well's with
  // the same options: no second computation) with intervals.
  REQUIRE(sum.wells.size() == 3);
  design::Options dopt;
  dopt.uncertainty = design::UncertaintyOptions{.replicates = 10};
  for (std::size_t i = 0; i < 2; ++i) {
    CAPTURE(wells[i].id);
    REQUIRE(sum.wells[i].result);
    const design::Result& r = *sum.wells[i].result;
    const design::Result d = design::design_well(s, wells[i], dopt);
    CHECK(r.tau_recommended == d.tau_recommended);
    REQUIRE(r.uncertainty);
    CHECK(r.uncertainty->spread_available);
    CHECK(r.uncertainty->tau_star.lo == d.uncertainty->tau_star.lo);
    CHECK(r.uncertainty->tau_star.hi == d.uncertainty->tau_star.hi);
    const std::string row = row_of(html, wells[i].id);
    REQUIRE(!row.empty());
    // "v [lo, hi]" with the interval on its own line.
    const auto cell = [](std::string text) { return text.replace(text.find(" ["), 2, "<br><small>["); };
    CHECK(row.find(cell(design::with_interval(r.tau_star, &r.uncertainty->tau_star))) != std::string::npos);
    CHECK(row.find(cell(design::with_interval(r.band_hi, &r.uncertainty->band_hi))) != std::string::npos);
    const int digits = std::max(design::decimals_for_width(r.uncertainty->tau_star.width(), 3), 0);
    CHECK(row.find(fmt::format("<b>{:.{}f}</b>", r.tau_recommended, digits)) != std::string::npos);
    CHECK(row.find("conventional_source") != std::string::npos);
    // K* in both units in one cell, the production ratio right after it (before F_CD and the folds), so
    // the per-well answers fit a 1400-px window.
    const design::Interval kf{units::mD_ft_from_m3(r.uncertainty->K_star_m3.lo),
                              units::mD_ft_from_m3(r.uncertainty->K_star_m3.hi)};
    const std::string field_K = "<br><small>" +
                                design::with_interval(units::mD_ft_from_m3(r.K_star_m3), &kf, 0) +
                                " mD·ft</small></td>";
    REQUIRE(r.production);
    const design::ProductionPoint* ch = r.production->reference();
    REQUIRE(ch);
    const std::string ratio =
        fmt::format("<td><b>{:.3g}</b><br><small>K ratio {:.3g}<br>", r.production->ratio,
                    ch->K_m3 / r.production->conventional_point.K_m3);
    REQUIRE(row.find(field_K) != std::string::npos);
    CHECK(row.find(field_K) + field_K.size() == row.find(ratio));
    CHECK(html.find(report::detail::esc(r.recommendation_reason)) != std::string::npos);
  }
  CHECK(!sum.wells[2].result);
  CHECK(sum.wells[2].error.find("outside the response table") != std::string::npos);
  CHECK(html.find("no design: outside the response table") != std::string::npos);
  CHECK(html.find("<th>K* [µm²·cm]<br><small>[mD·ft]</small></th><th>production ratio J/J0<br>(K ratio)") !=
        std::string::npos);

  // The answer first, then the contents and the comparison; the provenance last.
  const auto pos = [&html](const char* what) { return html.find(what); };
  CHECK(pos("id=\"summary\"") < pos("<nav>"));
  CHECK(pos("<nav>") < pos("id=\"paper\""));
  CHECK(pos("id=\"paper\"") < pos("id=\"figures\""));
  CHECK(pos("id=\"figures\"") < pos("id=\"provenance\""));
  CHECK(pos("id=\"provenance\"") != std::string::npos);

  // The tornado: sorted by the change of K*, largest first, in the summary and in the drawn bars.
  REQUIRE(sum.tornado.size() == 8);
  for (std::size_t i = 1; i < sum.tornado.size(); ++i) {
    CHECK(report::tornado_effect(sum.tornado[i - 1]) >= report::tornado_effect(sum.tornado[i]));
  }
  const auto labels = first_ytics(slurp(dir / "sensitivity_tornado.gp"));
  REQUIRE(labels.size() == sum.tornado.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    CHECK(labels[i] == sum.tornado[i].factor + " " + sum.tornado[i].step);
  }
  CHECK(sum.tornado.front().factor != sum.tornado.back().factor);  // the order is not the input order

  // Seed-spread error bars at the table's nodes: K at (φ ± s_φ, w_f ± s_w) through the model.
  const std::string gp11 = slurp(dir / "fig11_conductivity_by_mesh.gp");
  CHECK(gp11.find("with yerrorbars") != std::string::npos);
  std::size_t bars = 0;
  for (const auto& r : read_csv(dir / "fig11_conductivity_by_mesh.csv")) {
    if (r.at("quantity") != "conductivity_um2_cm_seed_hi") continue;
    const surrogate::Query q = exact_query(r);
    const double phi = s.evaluate(surrogate::Field::porosity, q).value + 0.01;
    const double w = 1.03 * s.evaluate(surrogate::Field::channel_aperture, q).value;
    const double K =
        model::evaluate(phi, w, std::stod(r.at("d_ave_mm")) * 1e-3, model::r_over_l_from_tau(q.tau)).K;
    CHECK(std::stod(r.at("value")) == doctest::Approx(units::um2_cm_from_m3(K)).epsilon(1e-9));
    ++bars;
  }
  CHECK(bars == 3 * 5);  // every mesh at every stress node

  // Log K axis exactly where the panel's K spans two decades.
  std::size_t logs = 0;
  for (const char* id : {"fig11_conductivity_by_mesh", "fig13_conductivity_by_concentration",
                         "api_conductivity_vs_closure_stress"}) {
    CAPTURE(id);
    double lo = 1e300, hi = 0.0;
    for (const auto& r : read_csv(dir / (std::string(id) + ".csv"))) {
      if (r.at("quantity") != "conductivity_um2_cm") continue;
      lo = std::min(lo, std::stod(r.at("value")));
      hi = std::max(hi, std::stod(r.at("value")));
    }
    const bool log = slurp(dir / (std::string(id) + ".gp")).find("set logscale y") != std::string::npos;
    CHECK(log == (hi >= 100.0 * lo));
    logs += log ? 1 : 0;
  }
  CHECK(logs >= 1);  // the steep table's K vs σ spans more than two decades
  // No broken link or image: every src/href names a file of the report or an id of the page.
  std::size_t links = 0;
  for (const std::string attr : {"src=\"", "href=\""}) {
    for (auto at = html.find(attr); at != std::string::npos; at = html.find(attr, at + 1)) {
      const auto start = at + attr.size();
      const std::string target = html.substr(start, html.find('"', start) - start);
      CAPTURE(target);
      if (target.front() == '#')
        CHECK(html.find("id=\"" + target.substr(1) + "\"") != std::string::npos);
      else
        CHECK(fs::exists(dir / target));
      ++links;
    }
  }
  CHECK(links > 5 * sum.figures.size());
  // The comparison rows are on the page.
  for (const auto& r : sum.paper) CHECK(html.find("id=\"paper-" + r.id + "\"") != std::string::npos);
}

TEST_CASE("plot: log axis rule and NaN for values a log axis cannot draw") {
  report::Panel p;
  report::Series s;
  s.title = "K";
  s.x = {1.0, 2.0, 3.0};
  s.y = {0.0, 5.0, 499.0};
  p.series.push_back(s);
  CHECK(!report::spans_decades(p));  // 5 → 499: under two decades (0 is not positive)
  p.series[0].y[2] = 500.0;
  CHECK(report::spans_decades(p));
  CHECK(report::has_non_positive(p));
  p.log_y = true;
  report::Plot plot;
  plot.panels.push_back(p);
  const std::string gp = report::gnuplot_script(plot, "x");
  CHECK(gp.find("set logscale y") != std::string::npos);
  CHECK(gp.find("1 NaN\n2 5\n3 500\n") != std::string::npos);
  plot.panels[0].series[0].y_lo = {0.0, 4.0};  // wrong length
  plot.panels[0].series[0].y_hi = {0.0, 6.0};
  CHECK_THROWS_AS(report::gnuplot_script(plot, "x"), std::invalid_argument);
}

TEST_CASE("--units field: the page, the axes and the CSV quantities in field units") {
  const surrogate::Surrogate s(spread_table());
  const auto wells = test_wells();
  report::Options o = quick_options(0);
  o.units = design::OutUnits{true};
  const fs::path dir = fresh_dir("field_units");
  const auto sum = report::write_report(s, std::span(wells).first(1), dir, o);
  const std::string html = slurp(dir / "index.html");
  CHECK(row_of(html, "W-chan").find(fmt::format("{:.4g} psi", units::psi_from_Pa(45e6))) !=
        std::string::npos);
  const std::string gp = slurp(dir / "fig11_conductivity_by_mesh.gp");
  CHECK(gp.find("Closure stress σ [psi]") != std::string::npos);
  CHECK(gp.find("Conductivity K [mD·ft]") != std::string::npos);
  std::size_t checked = 0;
  for (const auto& r : read_csv(dir / "fig11_conductivity_by_mesh.csv")) {
    CHECK(r.at("quantity").find("um2_cm") == std::string::npos);
    if (r.at("quantity") != "conductivity_mD_ft") continue;
    const surrogate::Query q = exact_query(r);
    CHECK(std::stod(r.at("value")) ==
          doctest::Approx(units::mD_ft_from_m3(design::conductivity_m3(s, q))).epsilon(1e-9));
    ++checked;
  }
  CHECK(checked == 3 * 5);
  CHECK(slurp(dir / "fig12_porosity_aperture_by_concentration.gp").find("Channel aperture w_f [in]") !=
        std::string::npos);
  CHECK(sum.figures.size() == 17);
}

TEST_CASE("'where this model differs from the paper': every row computed from the table, and moves with it") {
  surrogate::Table t = spread_table();
  const auto rows_of = [](const surrogate::Table& table) {
    const surrogate::Surrogate s(table);
    report::Summary sum;
    sum.base = {"20/40", 0.63e-3, table.axes.mesh[0].d_ave_m, 8.0, 32e9, 0.8, 41.4e6, {}};
    report::Options o;
    o.replicates = 0;
    report::detail::AxisNotes notes;
    design::Options dopt;
    report::detail::Context cx{s, table.axes, o, o.units, fs::path(), sum, dopt, notes};
    report::detail::paper_comparison(cx);
    return sum;
  };
  const surrogate::Surrogate s(t);
  const report::Summary sum = rows_of(t);
  const auto row = [](const report::Summary& x, const std::string& id) {
    for (const auto& r : x.paper)
      if (r.id == id) return r;
    return report::PaperRow{};
  };
  for (const char* id : {"tau_star", "band", "K_drop_5_10_c6", "K_drop_5_10_c8", "K_drop_5_10_c10",
                         "aperture_gap_10MPa", "aperture_gap_41.4MPa", "porosity_trend", "bond_failures"}) {
    CAPTURE(id);
    CHECK(row(sum, id).id == id);
  }
  CHECK(sum.paper_skipped.empty());
  // τ* is design::design's at the base case; the paper's 0.75 is quoted, not computed.
  const design::Result d = design::design(s, {"20/40", 8.0, 32e9, 41.4e6}, design::Options{});
  CHECK(row(sum, "tau_star").model_value == d.tau_star);
  CHECK(row(sum, "tau_star").paper.find("0.75") != std::string::npos);
  // The K drop from 5 to 10 MPa at each concentration, against the paper's number for that concentration.
  const auto K = [](const surrogate::Surrogate& x, double c, double sigma) {
    return design::conductivity_m3(x, surrogate::Query{"20/40", c, 32e9, std::nullopt, 0.8, sigma});
  };
  CHECK(row(sum, "K_drop_5_10_c8").model_value ==
        doctest::Approx(100.0 * (1.0 - K(s, 8.0, 10e6) / K(s, 8.0, 5e6))).epsilon(1e-12));
  CHECK(row(sum, "K_drop_5_10_c8").paper.find("53.5 %") != std::string::npos);
  CHECK(row(sum, "K_drop_5_10_c6").paper.find("52.3 %") != std::string::npos);

  // Change the table (the channel aperture at the 15 MPa nodes −20 %): the drop row changes with it.
  const auto w = static_cast<int>(surrogate::Field::channel_aperture);
  for (std::size_t k = 0; k < t.values[w].size(); ++k) {
    if (k % t.axes.stress_Pa.size() == 1) t.values[w][k] *= 0.8;  // σ is the fastest axis; node 1 = 15 MPa
  }
  const surrogate::Surrogate s2(t);
  const report::Summary changed = rows_of(t);
  const double before = row(sum, "K_drop_5_10_c8").model_value,
               after = row(changed, "K_drop_5_10_c8").model_value;
  CHECK(after > before + 1.0);
  CHECK(after == doctest::Approx(100.0 * (1.0 - K(s2, 8.0, 10e6) / K(s2, 8.0, 5e6))).epsilon(1e-12));
}

TEST_CASE("the report on the shipped default-grid.h5 with the Shengli wells does not stop") {
  const fs::path src(CHANFRAC_SOURCE_DIR);
  const surrogate::Surrogate s(surrogate::read_table(src / "data/tables/default-grid.h5"));
  const wells::WellFile wf = wells::read_wells(src / "data/wells/shengli-a11.csv");
  report::Options o = quick_options(0);
  const fs::path dir = fresh_dir("default_grid");
  const report::Summary sum = report::write_report(s, wf.wells, dir, o);
  CHECK(sum.wells.size() == wf.wells.size());
  for (const auto& w : sum.wells) CHECK((w.result.has_value() || !w.error.empty()));
  for (const auto& sk : sum.skipped) CHECK(!sk.reason.empty());
  CHECK(!sum.figures.empty());
  CHECK(slurp(dir / "index.html").find("id=\"summary\"") != std::string::npos);
}

TEST_CASE("a table with closed nodes (schema 3): open values drawn, closed ones named, the report goes on") {
  surrogate::Table t = spread_table();
  const auto& ax = t.axes;
  t.closed.assign(ax.size(), 0);
  std::size_t closed = 0;
  for (std::size_t flat = 0; flat < ax.size(); ++flat) {
    const std::size_t is = flat % ax.stress_Pa.size(), it = (flat / ax.stress_Pa.size()) % ax.tau.size();
    if (is + 1 != ax.stress_Pa.size() || it != 0) continue;  // τ = 0.2 closed at 55 MPa
    t.valid[flat] = 0;
    t.closed[flat] = 1;
    t.seeds[flat] = 0;
    for (std::size_t f = 0; f < surrogate::field_count; ++f) {
      t.values[f][flat] = std::nan("");
      t.spread[f][flat] = 0.0;
    }
    ++closed;
  }
  REQUIRE(closed == 27);
  const surrogate::Surrogate s(std::move(t));
  report::Options o = quick_options(0);
  const fs::path dir = fresh_dir("closed_nodes");
  report::Summary sum;
  REQUIRE_NOTHROW(sum = report::write_report(s, {}, dir, o));
  const auto named = std::count_if(sum.figures.begin(), sum.figures.end(), [](const report::FigureRecord& f) {
    return f.caption.find("in closed cells of the table") != std::string::npos;
  });
  CHECK(named >= 1);  // Fig. 14 by τ reaches the closed τ = 0.2 at 55 MPa
  for (const auto& sk : sum.skipped) CHECK(!sk.reason.empty());
  CHECK(fs::exists(dir / "index.html"));
}

TEST_CASE(
    "the intervals' method on the page and in the caption is the one that ran (per-seed or parametric)") {
  // The v2 partial table (schema 3, per-seed values) was described as the parametric bootstrap.
  surrogate::Table t = spread_table();
  const std::size_t n = t.axes.size();
  t.per_seed.seeds = {1, 2};
  for (auto& v : t.per_seed.values) v.assign(2 * n, 0.0);
  t.per_seed.state.assign(2 * n, static_cast<unsigned char>(surrogate::SeedCode::open));
  for (std::size_t f = 0; f < surrogate::field_count; ++f)
    for (std::size_t k = 0; k < n; ++k) {
      t.per_seed.values[f][2 * k] = t.values[f][k] - t.spread[f][k] / std::sqrt(2.0);
      t.per_seed.values[f][2 * k + 1] = t.values[f][k] + t.spread[f][k] / std::sqrt(2.0);
    }
  const std::vector<wells::Well> wells{report_checks::channel_well("W-seeds")};
  const auto page = [&wells](surrogate::Table table, const char* name) {
    const surrogate::Surrogate s(std::move(table));
    const fs::path dir = fresh_dir(name);
    const report::Summary sum = report::write_report(s, wells, dir, quick_options(10));
    REQUIRE(sum.wells.size() == 1);
    REQUIRE(sum.wells[0].result);
    REQUIRE(sum.wells[0].result->uncertainty);
    return slurp(dir / "index.html");
  };
  const std::string seeds = report::detail::esc(design::uncertainty_seed_method_text);
  const std::string parametric = report::detail::esc(design::uncertainty_method_text);
  const std::string with_seeds = page(t, "method_seeds");
  CHECK(with_seeds.find(seeds) != std::string::npos);
  CHECK(with_seeds.find(parametric) == std::string::npos);
  t.per_seed = {};
  const std::string without = page(t, "method_parametric");
  CHECK(without.find(parametric) != std::string::npos);
  CHECK(without.find(seeds) == std::string::npos);
}
