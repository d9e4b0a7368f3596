// The recommendation rule (recommend.hpp).
#include "design/recommend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/gsl.hpp"
#include "text/number.hpp"

namespace chanfrac::design {

namespace {

std::string pct(double v) { return text::significant(100.0 * v, 3) + " %"; }

std::string num(double v) { return text::significant(v, 3); }

/// Which indicators fail at p, in words.
std::string failing(const CurvePoint& p, double d_ave_m, const StabilityThresholds& t) {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  if (p.closed) add("the fracture closes at a table node next to this tau");
  if (std::isfinite(p.bond_failure_fraction) && p.bond_failure_fraction > t.max_bond_failure_fraction) {
    add("bond failures " + pct(p.bond_failure_fraction) + " > " + pct(t.max_bond_failure_fraction));
  }
  if (std::isfinite(p.height_retention) && p.height_retention < t.min_height_retention) {
    add("height retention " + pct(p.height_retention) + " < " + pct(t.min_height_retention));
  }
  const double g = p.aperture_m / d_ave_m;
  if (std::isfinite(g) && g < t.min_channel_grains) {
    add("channel aperture " + num(g) + " d_ave < " + num(t.min_channel_grains) + " d_ave");
  }
  return out;
}

}  // namespace

std::string recommendation_rule(const StabilityThresholds& t) {
  return "tau_rec = tau* if the pillar there is stable (bond failures <= " +
         pct(t.max_bond_failure_fraction) + ", height retention >= " + pct(t.min_height_retention) +
         ", channel aperture >= " + num(t.min_channel_grains) +
         " d_ave); else the smallest stable tau in (tau*, band_hi]; else tau* with a warning. K is never "
         "lowered unless the indicators gain";
}

double stability_margin(const CurvePoint& p, double d_ave_m, const StabilityThresholds& t) {
  if (p.closed) return -1.0;  // a closed node in the cell: not stable (docs/formats.md "Node states")
  double m = std::numeric_limits<double>::infinity();
  if (std::isfinite(p.bond_failure_fraction))
    m = std::min(m, t.max_bond_failure_fraction - p.bond_failure_fraction);
  if (std::isfinite(p.height_retention)) m = std::min(m, p.height_retention - t.min_height_retention);
  const double g = p.aperture_m / d_ave_m;
  if (std::isfinite(g)) m = std::min(m, g - t.min_channel_grains);
  return m;
}

Recommendation recommend(const std::vector<CurvePoint>& curve, const std::function<CurvePoint(double)>& point,
                         double tau_star, double band_hi, double d_ave_m, const StabilityThresholds& t) {
  const std::function<double(double)> margin = [&](double tau) {
    return stability_margin(point(tau), d_ave_m, t);
  };
  const CurvePoint at_star = point(tau_star);
  if (stability_margin(at_star, d_ave_m, t) >= 0.0) {
    return {tau_star, RecommendationCase::kOptimumStable,
            "the pillar at tau* meets every stability threshold: nothing to gain from a lower K"};
  }
  const std::string why = failing(at_star, d_ave_m, t);
  double prev = tau_star;
  std::vector<double> taus;
  for (const CurvePoint& p : curve) {
    if (p.tau > tau_star && p.tau < band_hi) taus.push_back(p.tau);
  }
  taus.push_back(band_hi);
  for (const double tau : taus) {
    if (margin(tau) >= 0.0) {
      const double root = model::gsl::brent_root(margin, prev, tau, 1e-8);
      // The root has m = 0 within tolerance; step to the stable side of it.
      const double tr = margin(root) >= 0.0 ? root : tau;
      return {tr, RecommendationCase::kMovedToStable,
              "at tau* " + why +
                  "; tau_rec is the smallest tau above tau* in the band where every threshold holds"};
    }
    prev = tau;
  }
  return {tau_star, RecommendationCase::kNoStableInBand,
          "at tau* " + why + ", and no tau up to band_hi meets every threshold: tau_rec = tau*"};
}

}  // namespace chanfrac::design
