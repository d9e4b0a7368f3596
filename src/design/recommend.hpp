#pragma once
// The recommended τ (issue 18): a rule backed by the table's pillar-stability indicators.
//
// Indicators at a τ (CurvePoint): bond-failure fraction b = (tensile + shear) / initial bonds, height
// retention h = pillar height / h0, and channel opening g = w_f / d_ave (channel aperture in grain
// diameters; below one grain the channel is closed for flow of the pack's size).
// Thresholds (StabilityThresholds, user-settable, defaults below; the paper gives none, these are the
// tool's stated engineering choices): b ≤ 5 %, h ≥ 50 %, g ≥ 1. A τ is *stable* when every available
// indicator meets its threshold (a NaN indicator, e.g. no bonds in the table, is not used) and its table
// cell has no closed node (CurvePoint::closed: the fracture closes there; margin −1).
// Rule:
//   1. τ* stable ⇒ τ_rec = τ* (no move to a lower K: the indicators show nothing to gain).
//   2. else τ_rec = the smallest τ in (τ*, band_hi] that is stable: the first stable grid point of the
//      curve, refined by Brent on the stability margin m(τ) = min(b_max − b, h − h_min, g − g_min)
//      (paper §5.2: a larger τ than the optimum keeps pillars more stable; staying in the band keeps
//      K ≥ f K*).
//   3. no stable τ up to band_hi ⇒ τ_rec = τ*, with a warning naming the failing indicator.
#include <functional>
#include <string>
#include <vector>

#include "design/design.hpp"

namespace chanfrac::design {

/// How τ_rec was chosen.
enum class RecommendationCase { kOptimumStable, kMovedToStable, kNoStableInBand };

struct Recommendation {
  double tau = 0.0;
  RecommendationCase which = RecommendationCase::kOptimumStable;
  std::string reason;  ///< in words, with the indicator values that decided
};

/// The rule in words with the thresholds' values.
std::string recommendation_rule(const StabilityThresholds& t);

/// Stability margin of a point (header): ≥ 0 iff stable. d_ave [m] of the analytical model.
double stability_margin(const CurvePoint& p, double d_ave_m, const StabilityThresholds& t);

/// Apply the rule. `curve` is the design's curve (sorted by τ), `point(τ)` evaluates a curve point.
Recommendation recommend(const std::vector<CurvePoint>& curve, const std::function<CurvePoint(double)>& point,
                         double tau_star, double band_hi, double d_ave_m, const StabilityThresholds& t);

}  // namespace chanfrac::design
