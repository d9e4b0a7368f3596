// The report on small synthetic tables: every figure, image and CSV exists and is well formed, the CSV
// values are what the surrogate + model (and design) give at the CSV's own conditions, the HTML
// references every figure, and figures the table cannot support are skipped with a reason.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "design/design.hpp"
#include "model/conductivity.hpp"
#include "model/mesh.hpp"
#include "report/figure.hpp"
#include "report/plot.hpp"
#include "report/report.hpp"
#include "report_checks.hpp"
#include "report_setup.hpp"
#include "support/synthetic_table.hpp"
#include "surrogate/interpolator.hpp"

namespace fs = std::filesystem;
using namespace chanfrac;
using report_checks::exact_query;
using report_checks::fresh_dir;
using report_checks::peaked_response;
using report_checks::quick_options;
using report_checks::read_csv;
using report_checks::report_axes;
using report_checks::slurp;

namespace {

double clamp_to(const std::vector<double>& axis, double v) {
  return std::clamp(v, axis.front(), axis.back());
}

/// The query a CSV row's condition columns describe (mesh by label when given, else by the table's
/// mesh coordinate).
surrogate::Query row_query(const surrogate::Axes& ax, const std::map<std::string, std::string>& r) {
  surrogate::Query q;
  if (!r.at("mesh").empty())
    q.mesh = r.at("mesh");
  else
    q.mesh = std::stod(r.at("table_d_ave_mm")) * 1e-3;
  q.concentration_kg_m2 = clamp_to(ax.concentration_kg_m2, std::stod(r.at("concentration_kg_m2")));
  q.modulus_Pa = clamp_to(ax.modulus_Pa, std::stod(r.at("modulus_GPa")) * 1e9);
  q.tau = clamp_to(ax.tau, std::stod(r.at("tau")));
  q.stress_Pa = clamp_to(ax.stress_Pa, std::stod(r.at("closure_stress_MPa")) * 1e6);
  return q;
}

/// Porosity, aperture, conductivity and bond failures recomputed from the surrogate and the model, K with
/// the row's own d_ave_mm (checked against the catalogue's sieve d_ave where the row names its mesh).
std::optional<double> expected(const surrogate::Surrogate& s, const surrogate::Query& q,
                               const std::string& quantity, double d_ave_m) {
  using surrogate::Field;
  if (quantity == "porosity") return s.evaluate(Field::porosity, q).value;
  if (quantity == "aperture_mm") return s.evaluate(Field::channel_aperture, q).value * 1e3;
  if (quantity == "bond_failures")
    return s.evaluate(Field::tensile_failures, q).value + s.evaluate(Field::shear_failures, q).value;
  if (quantity == "conductivity_um2_cm") {
    const double phi = s.evaluate(Field::porosity, q).value;
    const double w = s.evaluate(Field::channel_aperture, q).value;
    return model::evaluate(phi, w, d_ave_m, model::r_over_l_from_tau(q.tau)).K / 1e-14;
  }
  return std::nullopt;
}

void check_images(const fs::path& dir, const std::string& id) {
  CAPTURE(id);
  const auto png = report_checks::png_info(slurp(dir / (id + ".png")));
  CHECK(png.signature);
  CHECK(png.ihdr);
  CHECK(png.width >= 300);
  CHECK(png.width <= 10000);
  CHECK(png.height >= 200);
  CHECK(png.height <= 10000);
  const std::string svg = slurp(dir / (id + ".svg"));
  CHECK(svg.find("<svg") != std::string::npos);
  std::string why;
  CHECK_MESSAGE(report_checks::svg_well_formed(svg, why), why);
  CHECK(fs::exists(dir / (id + ".gp")));
}

}  // namespace

TEST_CASE("full report on a 3×3×3×6×5 synthetic table with wells") {
  const surrogate::Surrogate s(testing::make_synthetic_table(report_axes(), peaked_response));
  const auto& ax = s.table().axes;
  std::vector<wells::Well> wells(2, report_checks::channel_well("W-in", std::nullopt));
  wells[1].id = "W-out";
  wells[1].min_horizontal_stress_Pa = 80e6;  // beyond the table's 55 MPa

  report::Options o = quick_options(10, 32);
  const fs::path dir = fresh_dir("full");
  const report::Summary sum = report::write_report(s, wells, dir, o);

  const std::vector<std::string> ids{"fig10_porosity_aperture_by_mesh",
                                     "fig11_conductivity_by_mesh",
                                     "fig12_porosity_aperture_by_concentration",
                                     "fig13_conductivity_by_concentration",
                                     "fig14_porosity_failures_by_tau",
                                     "fig15_aperture_by_tau",
                                     "fig16_conductivity_vs_tau_by_stress",
                                     "fig17_aperture_vs_lambda_by_modulus",
                                     "fig18_conductivity_vs_lambda_by_modulus",
                                     "fig19_aperture_vs_lambda_by_stress",
                                     "fig20_conductivity_vs_lambda_by_stress",
                                     "fig23_conductivity_vs_tau_by_lambda",
                                     "wells_conductivity_vs_tau",
                                     "wells_tornado",
                                     "api_conductivity_vs_closure_stress",
                                     "sensitivity_tornado",
                                     "sensitivity_sobol"};
  std::set<std::string> written;
  for (const auto& f : sum.figures) written.insert(f.id);
  for (const auto& id : ids) CHECK_MESSAGE(written.count(id) == 1, id);
  CHECK(sum.figures.size() == ids.size());
  CHECK(sum.skipped.empty());
  CHECK(sum.base.mesh == "20/40");
  CHECK(sum.base.concentration_kg_m2 == 8.0);
  CHECK(sum.base.modulus_Pa == 32e9);
  CHECK(sum.base.tau == 0.8);  // the table τ nearest 0.75
  CHECK(sum.base.stress_Pa == 41.4e6);
  // The out-of-table well is named in the notes, the other has its panel.
  CHECK(std::any_of(sum.notes.begin(), sum.notes.end(),
                    [](const std::string& n) { return n.find("W-out") != std::string::npos; }));

  const std::string html = slurp(dir / "index.html");
  for (const auto& f : sum.figures) {
    CAPTURE(f.id);
    check_images(dir, f.id);
    CHECK(html.find("src=\"" + f.id + ".png\"") != std::string::npos);
    CHECK(html.find("href=\"" + f.id + ".svg\"") != std::string::npos);
    CHECK(html.find("href=\"" + f.id + ".csv\"") != std::string::npos);
    CHECK(!f.caption.empty());
    const auto rows = read_csv(dir / (f.id + ".csv"));
    CHECK(rows.size() == f.rows);
    CHECK(!rows.empty());
  }
  CHECK(html.find("W-out") != std::string::npos);

  // Every plotted surrogate/model value equals a fresh evaluation at the row's own conditions.
  std::size_t checked = 0;
  for (const auto& f : sum.figures) {
    for (const auto& r : read_csv(dir / (f.id + ".csv"))) {
      CHECK(r.at("#columns") == "12");
      const std::string& quantity = r.at("quantity");
      if (r.at("tau").empty()) continue;  // Sobol index rows have no single condition
      const auto q = row_query(ax, r);
      const double d_ave_m = std::stod(r.at("d_ave_mm")) * 1e-3;
      if (!r.at("mesh").empty()) {  // the sieve d_ave (DESIGN §3), not the table's DEM grain size
        CHECK(d_ave_m == doctest::Approx(model::d_ave_m(r.at("mesh"))).epsilon(1e-12));
      }
      const auto want = expected(s, q, quantity, d_ave_m);
      if (!want) continue;
      CAPTURE(f.id);
      CAPTURE(quantity);
      CHECK(std::stod(r.at("value")) == doctest::Approx(*want).epsilon(1e-9));
      ++checked;
    }
  }
  CHECK(checked > 500);

  // Fig. 16: τ*, K* and the band are design::design's at the row's conditions.
  design::Options dopt;
  std::size_t designs = 0;
  for (const auto& r : read_csv(dir / "fig16_conductivity_vs_tau_by_stress.csv")) {
    const std::string& quantity = r.at("quantity");
    if (quantity != "tau_star" && quantity != "band_lo" && quantity != "band_hi") continue;
    const design::Conditions c{r.at("mesh"), std::stod(r.at("concentration_kg_m2")),
                               std::stod(r.at("modulus_GPa")) * 1e9,
                               clamp_to(ax.stress_Pa, std::stod(r.at("closure_stress_MPa")) * 1e6)};
    const auto d = design::design(s, c, dopt);
    const double want = quantity == "tau_star" ? d.tau_star : quantity == "band_lo" ? d.band_lo : d.band_hi;
    CHECK(std::stod(r.at("value")) == doctest::Approx(want).epsilon(1e-9));
    ++designs;
  }
  CHECK(designs >= 3 * 5);

  // Tornado: K* and τ* at each perturbed point are design::optimum's there, with the sensitivity
  // figures' (coarser) optimiser settings.
  const design::Options sopt = report::detail::Context::coarse(dopt);
  for (const auto& r : read_csv(dir / "sensitivity_tornado.csv")) {
    if (r.at("quantity") != "K_star_um2_cm" && r.at("quantity") != "tau_star") continue;
    const auto opt = design::optimum(s, row_query(ax, r), sopt);
    const double want = r.at("quantity") == "tau_star" ? opt.tau_star : opt.K_star_m3 / 1e-14;
    CHECK(std::stod(r.at("value")) == doctest::Approx(want).epsilon(1e-9));
  }
  CHECK(sum.tornado.size() == 8);  // four factors × (±10 %, ± one step)

  // Sobol: two outputs over the four inputs; the CSV carries the N and 2N indices of the summary.
  REQUIRE(sum.sobol.size() == 2);
  for (const auto& sr : sum.sobol) {
    CHECK(sr.inputs == std::vector<std::string>{"mesh", "c", "E", "σ"});
    CHECK(sr.result.at_n.samples == 32);
    CHECK(sr.result.at_2n.samples == 64);
    CHECK(sr.result.converged == (sr.result.max_change < o.sobol_tolerance));
  }
  const auto sobol_rows = read_csv(dir / "sensitivity_sobol.csv");
  for (const auto& r : sobol_rows) {
    if (r.at("panel") != "K*" || r.at("series") != "σ N=64" || r.at("quantity") != "ST") continue;
    CHECK(std::stod(r.at("value")) == doctest::Approx(sum.sobol[0].result.at_2n.total[3]).epsilon(1e-12));
  }
}

TEST_CASE("report figures hold design's K(τ), τ* and band: Fig. 16 and the wells panel at sample points") {
  const surrogate::Surrogate s(testing::make_synthetic_table(report_axes(), peaked_response));
  const std::vector<wells::Well> wells{report_checks::channel_well("W")};
  report::Options o = quick_options(0);
  const fs::path dir = fresh_dir("design_values");
  report::write_report(s, wells, dir, o);
  // Every K(τ) curve point of Fig. 16 is design::conductivity_m3 there; τ* rows are design::optimum's.
  std::size_t curve = 0, stars = 0;
  for (const auto& r : read_csv(dir / "fig16_conductivity_vs_tau_by_stress.csv")) {
    const surrogate::Query q = exact_query(r);
    const double v = std::stod(r.at("value"));
    if (r.at("quantity") == "conductivity_um2_cm") {
      CHECK(v == doctest::Approx(design::conductivity_m3(s, q) / 1e-14).epsilon(1e-12));
      ++curve;
    } else if (r.at("quantity") == "tau_star") {
      CHECK(v == doctest::Approx(design::optimum(s, q).tau_star).epsilon(1e-12));
      ++stars;
    }
  }
  CHECK(curve > 50);
  CHECK(stars >= 5);
  // The wells panel: the band of design::design_well.
  const auto d = design::design_well(s, wells[0], design::Options{});
  std::size_t band = 0;
  for (const auto& r : read_csv(dir / "wells_conductivity_vs_tau.csv")) {
    if (r.at("quantity") == "band_lo")
      CHECK(std::stod(r.at("value")) == doctest::Approx(d.band_lo).epsilon(1e-12));
    if (r.at("quantity") == "band_hi")
      CHECK(std::stod(r.at("value")) == doctest::Approx(d.band_hi).epsilon(1e-12));
    if (r.at("quantity") == "K_star_um2_cm")
      CHECK(std::stod(r.at("value")) == doctest::Approx(d.K_star_m3 / 1e-14).epsilon(1e-12));
    band += r.at("quantity") == "band_lo" || r.at("quantity") == "band_hi";
  }
  CHECK(band == 2);
}

TEST_CASE("report base case: without 20/40 the nearest mesh is chosen by sieve d_ave") {
  // 40/70 and 30/50 only, stored with paper-radius DEM grains (twice the sieve size): 40/70's DEM d_ave is
  // 0.63 mm, 20/40's sieve d_ave. The nearest mesh to 20/40 by sieve size is 30/50.
  surrogate::Axes a;
  a.mesh = {{"40/70", 0.42e-3, 0.84e-3, 0.63e-3}, {"30/50", 0.60e-3, 1.20e-3, 0.90e-3}};
  a.concentration_kg_m2 = {8.0};
  a.modulus_Pa = {32e9};
  a.tau = {0.3, 0.8, 1.5};
  a.stress_Pa = {10e6, 40e6};
  const surrogate::Surrogate s(testing::make_synthetic_table(a, testing::plausible_response));
  report::Options o = quick_options(0);
  const auto sum = report::write_report(s, {}, fresh_dir("nearest_mesh"), o);
  CHECK(sum.base.mesh == "30/50");
  CHECK(sum.base.d_ave_m == doctest::Approx(0.45e-3).epsilon(1e-12));
  CHECK(sum.base.mesh_coordinate_m == 0.90e-3);
}

TEST_CASE("a table with one mesh and one concentration: figures needing two are skipped with the reason") {
  surrogate::Axes a;
  a.mesh = {testing::paper_meshes()[1]};  // 30/50 only
  a.concentration_kg_m2 = {7.0};
  a.modulus_Pa = {28e9, 36e9};
  a.tau = {0.3, 0.7, 1.2, 2.0};
  a.stress_Pa = {10e6, 30e6, 50e6};
  const surrogate::Surrogate s(testing::make_synthetic_table(a, testing::plausible_response));
  report::Options o = quick_options(0, 16);
  const fs::path dir = fresh_dir("degenerate");
  const auto sum = report::write_report(s, {}, dir, o);

  std::set<std::string> skipped;
  for (const auto& sk : sum.skipped) {
    skipped.insert(sk.id);
    CHECK(sk.reason.find("needs ≥ 2 values") != std::string::npos);
  }
  CHECK(skipped == std::set<std::string>{"fig10_porosity_aperture_by_mesh", "fig11_conductivity_by_mesh",
                                         "fig12_porosity_aperture_by_concentration",
                                         "fig13_conductivity_by_concentration"});
  CHECK(sum.figures.size() == 11);  // 14–20, 23, API steps, tornado, Sobol (no wells)
  const std::string html = slurp(dir / "index.html");
  for (const auto& sk : sum.skipped) {
    CHECK(html.find("id=\"" + sk.id + "\"") != std::string::npos);
  }
  for (const auto& f : sum.figures) check_images(dir, f.id);
  // The base case says which requested values the table lacks.
  CHECK(sum.base.mesh == "30/50");
  CHECK(sum.base.concentration_kg_m2 == 7.0);
  CHECK(sum.base.notes.size() >= 3);  // mesh, c, E (32 → 28 or 36), σ (41.4 → 50)
  CHECK(html.find("No 20/40 mesh in the table") != std::string::npos);
  // Sobol varies only the axes with two or more values.
  REQUIRE(!sum.sobol.empty());
  CHECK(sum.sobol[0].inputs == std::vector<std::string>{"E", "σ"});
  // d_ave and c have one value: the tornado keeps σ and E only.
  CHECK(sum.tornado.size() == 4);
}

TEST_CASE("plot: script quoting, datablocks, and input checks") {
  report::Plot p;
  p.title = "it's τ";
  report::Panel pan;
  pan.title = "a 'quoted' title";
  pan.x_label = "σ [MPa]";
  report::Series s1;
  s1.title = "s1";
  s1.x = {1.0, 2.0};
  s1.y = {3.0, 4.0};
  pan.series.push_back(s1);
  pan.bands.push_back({0.5, 1.5, "band"});
  pan.markers.push_back({1.2, "τ*"});
  p.panels.push_back(pan);
  const std::string gp = report::gnuplot_script(p, "x");
  CHECK(gp.find("'a ''quoted'' title'") != std::string::npos);
  CHECK(gp.find("set terminal pngcairo") != std::string::npos);
  CHECK(gp.find("set terminal svg") != std::string::npos);
  CHECK(gp.find("set output 'x.png'") != std::string::npos);
  CHECK(gp.find("set output 'x.svg'") != std::string::npos);
  CHECK(gp.find("$p0s0 << EOD\n1 3\n2 4\nEOD") != std::string::npos);

  report::Plot bad = p;
  bad.panels[0].series[0].y.pop_back();
  CHECK_THROWS_AS(report::gnuplot_script(bad, "x"), std::invalid_argument);
  bad = p;
  bad.panels[0].series[0].y[0] = std::nan("");
  CHECK_THROWS_AS(report::gnuplot_script(bad, "x"), std::invalid_argument);
  CHECK_THROWS_AS(report::gnuplot_script(report::Plot{}, "x"), std::invalid_argument);

  const fs::path dir = fresh_dir("plot");
  fs::create_directories(dir);
  report::render(p, dir, "quoted", "gnuplot");
  check_images(dir, "quoted");
  CHECK_THROWS_AS(report::render(p, dir, "missing", "/nonexistent/gnuplot"), report::PlotError);
}
