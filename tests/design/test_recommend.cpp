// The recommendation rule (design/recommend.hpp) on invented indicator curves with closed-form crossings.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "design/recommend.hpp"

using namespace chanfrac;

namespace {

constexpr double d_ave = 0.45e-3;

/// A curve point with the given indicators (K irrelevant to the rule).
design::CurvePoint pt(double tau, double b, double h, double grains) {
  design::CurvePoint p{};
  p.tau = tau;
  p.bond_failure_fraction = b;
  p.height_retention = h;
  p.aperture_m = grains * d_ave;
  return p;
}

std::vector<design::CurvePoint> grid(const std::function<design::CurvePoint(double)>& f) {
  std::vector<design::CurvePoint> c;
  for (int i = 0; i <= 30; ++i) c.push_back(f(0.1 * i));
  return c;
}

design::Recommendation rec(const std::function<design::CurvePoint(double)>& f, double tau_star = 1.0,
                           double band_hi = 2.5) {
  return design::recommend(grid(f), f, tau_star, band_hi, d_ave, {});
}

}  // namespace

TEST_CASE("stability margin: the smallest distance to a threshold, NaN indicators unused") {
  const design::StabilityThresholds t{};
  CHECK(design::stability_margin(pt(1, 0.02, 0.7, 3), d_ave, t) == doctest::Approx(0.03));
  CHECK(design::stability_margin(pt(1, 0.02, 0.52, 3), d_ave, t) == doctest::Approx(0.02));
  CHECK(design::stability_margin(pt(1, 0.0, 0.9, 0.8), d_ave, t) == doctest::Approx(-0.2));
  CHECK(design::stability_margin(pt(1, std::nan(""), 0.9, 3), d_ave, t) == doctest::Approx(0.4));
}

TEST_CASE("stable at tau*: tau_rec = tau*") {
  const auto r = rec([](double tau) { return pt(tau, 0.0, 0.8, 3.0); });
  CHECK(r.tau == 1.0);
  CHECK(r.which == design::RecommendationCase::kOptimumStable);
}

TEST_CASE("bond failures fall with tau: tau_rec where b = 5 %") {
  const auto r = rec([](double tau) { return pt(tau, 0.2 - 0.1 * tau, 0.8, 3.0); });  // b = 0.05 at 1.5
  CHECK(r.which == design::RecommendationCase::kMovedToStable);
  CHECK(r.tau == doctest::Approx(1.5).epsilon(1e-6));
  CHECK(r.reason.find("bond failures") != std::string::npos);
}

TEST_CASE("height retention and channel opening: the later crossing decides") {
  // h = 0.3 + 0.1 τ reaches 0.5 at τ = 2; g = 0.6 τ reaches 1 at τ = 5/3: both must hold ⇒ τ = 2.
  const auto r = rec([](double tau) { return pt(tau, 0.0, 0.3 + 0.1 * tau, 0.6 * tau); });
  CHECK(r.tau == doctest::Approx(2.0).epsilon(1e-6));
  CHECK(r.reason.find("height retention") != std::string::npos);
  CHECK(r.reason.find("channel aperture") != std::string::npos);
}

TEST_CASE("no stable tau up to band_hi: tau_rec = tau*, said why") {
  const auto r = rec([](double tau) { return pt(tau, 0.5, 0.8, 3.0); });
  CHECK(r.which == design::RecommendationCase::kNoStableInBand);
  CHECK(r.tau == 1.0);
  // Crossing beyond band_hi (b = 0.05 at τ = 1.5, band ends at 1.4): not taken.
  const auto s = rec([](double tau) { return pt(tau, 0.2 - 0.1 * tau, 0.8, 3.0); }, 1.0, 1.4);
  CHECK(s.which == design::RecommendationCase::kNoStableInBand);
  CHECK(s.tau == 1.0);
}
