// Stage-response figures (report/figures_stages.hpp): the seed statistics against hand-computed means and
// sample standard deviations, stages missing in some seeds, NaN left out; the plot's panels, series,
// error bars (the seeds' range) and the log K axis rule.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/figures_stages.hpp"
#include "report/plot.hpp"

using chanfrac::report::seed_statistics;
using chanfrac::report::stage_response_plot;
using chanfrac::report::StageCurve;
using chanfrac::report::StageSample;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

StageSample sample(double sigma, double phi, double k) {
  return {.stress_MPa = sigma,
          .porosity = phi,
          .aperture_mm = 6.0 - 0.01 * sigma,
          .k_um2_cm = k,
          .tensile_failures = sigma,
          .shear_failures = 2.0 * sigma,
          .pillar_radius_mm = 5.0};
}

/// Three seeds; seed 3 stops after 10 MPa (a closed fracture ends the record); K undefined at 20 MPa of
/// seed 2.
StageCurve three_seeds() {
  return {.label = "tau 0.75",
          .seeds = {{sample(5, 0.40, 100), sample(10, 0.38, 80), sample(20, 0.36, 60)},
                    {sample(5, 0.44, 110), sample(10, 0.40, 90), sample(20, 0.38, not_a_number)},
                    {sample(10, 0.45, 70), sample(5, 0.42, 90)}}};
}

}  // namespace

TEST_CASE("seed statistics: mean and sample sd per stage, over the seeds that have the stage") {
  const auto st = seed_statistics(three_seeds(), &StageSample::porosity);
  REQUIRE(st.stress_MPa == std::vector<double>{5, 10, 20});
  REQUIRE(st.n == std::vector<std::size_t>{3, 3, 2});
  // 5 MPa: 0.40, 0.44, 0.42 -> mean 0.42, deviations ∓0.02, 0 -> sd sqrt(0.0008 / 2) = 0.02
  CHECK(st.mean[0] == doctest::Approx(0.42).epsilon(1e-12));
  CHECK(st.sd[0] == doctest::Approx(0.02).epsilon(1e-9));
  // 10 MPa: 0.38, 0.40, 0.45 -> mean 0.41; squares 9e-4, 1e-4, 16e-4 -> sd sqrt(26e-4 / 2)
  CHECK(st.mean[1] == doctest::Approx(0.41).epsilon(1e-12));
  CHECK(st.sd[1] == doctest::Approx(std::sqrt(13e-4)).epsilon(1e-9));
  // 20 MPa: two seeds, 0.36 and 0.38 -> sd 0.02 / sqrt(2)
  CHECK(st.mean[2] == doctest::Approx(0.37).epsilon(1e-12));
  CHECK(st.sd[2] == doctest::Approx(0.02 / std::sqrt(2.0)).epsilon(1e-9));
  CHECK(st.min == std::vector<double>{0.40, 0.38, 0.36});
  CHECK(st.max == std::vector<double>{0.44, 0.45, 0.38});
}

TEST_CASE("seed statistics: NaN values are left out; one value has sd 0; an all-NaN stage is dropped") {
  auto st = seed_statistics(three_seeds(), &StageSample::k_um2_cm);
  REQUIRE(st.stress_MPa == std::vector<double>{5, 10, 20});
  CHECK(st.n[2] == 1);
  CHECK(st.mean[2] == 60.0);
  CHECK(st.sd[2] == 0.0);
  StageCurve c = three_seeds();
  c.seeds[0][2].k_um2_cm = not_a_number;
  st = seed_statistics(c, &StageSample::k_um2_cm);
  CHECK(st.stress_MPa == std::vector<double>{5, 10});
}

TEST_CASE("stage-response plot: six panels, one series per curve, the mean with the seeds' range as bars") {
  StageCurve other = three_seeds();
  other.label = "tau 0.1";
  other.seeds.pop_back();
  const chanfrac::report::Plot p = stage_response_plot("reading d", {three_seeds(), other});
  REQUIRE(p.panels.size() == 6);
  const auto& phi = p.panels[0];
  REQUIRE(phi.series.size() == 2);
  CHECK(phi.series[0].title == "tau 0.75 (3 seeds)");
  CHECK(phi.series[1].title == "tau 0.1 (2 seeds)");
  CHECK(phi.x_label.find("[MPa]") != std::string::npos);
  CHECK(phi.y_label.find("porosity") != std::string::npos);
  REQUIRE(phi.series[0].has_y_errors());
  CHECK(phi.series[0].y[1] == doctest::Approx(0.41).epsilon(1e-12));
  CHECK(phi.series[0].y_lo == std::vector<double>{0.40, 0.38, 0.36});
  CHECK(phi.series[0].y_hi == std::vector<double>{0.44, 0.45, 0.38});
  // shear panel: 2 σ per seed, no spread
  CHECK(p.panels[4].series[0].y == std::vector<double>{10, 20, 40});
  // K spans less than a decade here (60-110): linear axis; with 60-1000 it is logarithmic
  CHECK_FALSE(p.panels[2].log_y);
  StageCurve wide = three_seeds();
  wide.seeds[0][0].k_um2_cm = 1000;
  CHECK(stage_response_plot("wide", {wide}).panels[2].log_y);
  CHECK_FALSE(stage_response_plot("wide", {wide}).panels[0].log_y);
  CHECK_NOTHROW((void)chanfrac::report::gnuplot_script(p, "stages"));
}

TEST_CASE("stage-response plot: no curves, or no finite value of a quantity, is an error naming it") {
  CHECK_THROWS_AS((void)stage_response_plot("x", {}), std::invalid_argument);
  StageCurve c = three_seeds();
  for (auto& seed : c.seeds)
    for (auto& s : seed) s.k_um2_cm = not_a_number;
  CHECK_THROWS_WITH_AS((void)stage_response_plot("x", {c}), doctest::Contains("Conductivity"),
                       std::invalid_argument);
}
