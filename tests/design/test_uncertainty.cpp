// Intervals from the seed spread (design/uncertainty.hpp) on synthetic tables with a stated spread.
// The bootstrap has no closed form; what is checked is what the method promises: zero width without
// spread, collapse onto the design's values as the spread vanishes, width linear in the spread and
// falling as 1/√seeds (the standard error of the mean), determinism under the fixed seed; and the
// digit rule of the text.
#include <doctest/doctest.h>

#include <cmath>

#include "design/design.hpp"
#include "design/design_text.hpp"
#include "design/uncertainty.hpp"
#include "support/synthetic_table.hpp"

using namespace chanfrac;
using surrogate::Field;
using surrogate::Mesh;

namespace {

/// The saturating table with a relative spread `rel` of porosity and aperture at every node, `seeds`
/// seeds per node.
surrogate::Surrogate with_spread(double rel, int seeds) {
  surrogate::Table t = testing::make_synthetic_table(testing::small_axes(), testing::saturating_response);
  for (const Field f : {Field::porosity, Field::channel_aperture}) {
    const auto k = static_cast<int>(f);
    for (std::size_t i = 0; i < t.values[k].size(); ++i) t.spread[k][i] = rel * t.values[k][i];
  }
  for (auto& n : t.seeds) n = seeds;
  return surrogate::Surrogate(std::move(t));
}

const design::Conditions well{"30/50", 8.0, 34e9, 50e6};

design::Uncertainty run(const surrogate::Surrogate& s, int replicates = 60) {
  return design::seed_uncertainty(s, well, {}, {.replicates = replicates});
}

}  // namespace

TEST_CASE("no seed spread: zero-width intervals at the design's own values") {
  const surrogate::Surrogate s = with_spread(0.0, 1);
  const design::Uncertainty u = run(s);
  const design::Result r = design::design(s, well, {});
  CHECK_FALSE(u.spread_available);
  CHECK(u.tau_star.lo == doctest::Approx(r.tau_star).epsilon(1e-9));
  CHECK(u.tau_star.hi == doctest::Approx(r.tau_star).epsilon(1e-9));
  CHECK(u.band_hi.width() == 0.0);
  CHECK(u.K_star_m3.lo == doctest::Approx(r.K_star_m3).epsilon(1e-9));
}

TEST_CASE("vanishing spread: the intervals close onto the design's tau*, band and K*") {
  const surrogate::Surrogate s = with_spread(1e-7, 2);
  const design::Uncertainty u = run(s);
  const design::Result r = design::design(s, well, {});
  CHECK(u.spread_available);
  CHECK(u.K_star_m3.lo == doctest::Approx(r.K_star_m3).epsilon(1e-5));
  CHECK(u.K_star_m3.hi == doctest::Approx(r.K_star_m3).epsilon(1e-5));
  CHECK(u.band_lo.lo == doctest::Approx(r.band_lo).epsilon(1e-4));
  CHECK(u.band_hi.hi == doctest::Approx(r.band_hi).epsilon(1e-4));
  CHECK(u.K_star_m3.lo <= u.K_star_m3.hi);
}

TEST_CASE("interval width: linear in the spread, 1/sqrt(seeds) (standard error of the mean)") {
  const double w1 = run(with_spread(0.01, 4)).K_star_m3.width();
  const double w2 = run(with_spread(0.02, 4)).K_star_m3.width();
  const double w16 = run(with_spread(0.02, 16)).K_star_m3.width();
  CHECK(w1 > 0.0);
  CHECK(w2 / w1 == doctest::Approx(2.0).epsilon(0.05));   // same draws, scaled: linear regime
  CHECK(w2 / w16 == doctest::Approx(2.0).epsilon(0.05));  // 16 seeds: half the standard error of 4
  const design::Uncertainty a = run(with_spread(0.02, 4));
  const design::Uncertainty b = run(with_spread(0.02, 4));
  CHECK(a.tau_star.lo == b.tau_star.lo);  // fixed seed: reproducible
  CHECK(a.band_hi.hi == b.band_hi.hi);
}

TEST_CASE("bad options are refused") {
  const surrogate::Surrogate s = with_spread(0.01, 2);
  CHECK_THROWS_AS(design::seed_uncertainty(s, well, {}, {.replicates = 5}), std::invalid_argument);
  CHECK_THROWS_AS(design::seed_uncertainty(s, well, {}, {.coverage = 1.0}), std::invalid_argument);
}

TEST_CASE("digits no finer than the interval") {
  CHECK(design::decimals_for_width(0.5) == 1);
  CHECK(design::decimals_for_width(0.05) == 2);
  CHECK(design::decimals_for_width(0.099) == 2);
  CHECK(design::decimals_for_width(768.0) == -2);
  CHECK(design::decimals_for_width(0.0, 3) == 3);
  const design::Interval i{1.31, 1.52};
  CHECK(design::with_interval(1.4049, &i) == "1.4 [1.3, 1.5]");
  const design::Interval k{7272.0, 8040.0};
  CHECK(design::with_interval(7406.0, &k, 0) == "7400 [7300, 8000]");
  CHECK(design::with_interval(1.40449, nullptr) == "1.404");
}
