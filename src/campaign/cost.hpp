#pragma once
// Cost model of campaign points: how long a point will take, from the points already computed. Used for
// the ETA of `campaign run` and the time left of `campaign status`.
//
// Point cost varies by two orders of magnitude across a plan (docs/campaign.md: 15 s for 20/40 at τ ≥ 0.3,
// 280 s for 30/50 at τ 0.03, with 2 workers), mostly by mesh (pillar particle count) and τ (cell area,
// i.e. rock particles, and the crushing of small-τ pillars); concentration and E move it little. An ETA
// that averages the points finished so far is therefore wrong by hours when a run starts with the cheap
// points. The model here:
//   - the timings are grouped in (mesh, τ) cells; a cell's cost is the median of its timings;
//   - a cell with no timing is predicted from log t = a_mesh + b_τ, fitted by least squares (alternating
//     means) to the log medians of the cells that have timings, so that 40/70 at τ 0.03 is predicted from
//     40/70 at other τ and other meshes at τ 0.03;
//   - a mesh or a τ never timed takes the mean of the other axis's terms; nothing timed at all: unknown.
// The timings are wall seconds as recorded by the store (PointResult::wall_seconds), which include the
// contention of the run that computed them: an estimate for a run with as many workers per core.
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "campaign/point.hpp"

namespace chanfrac::campaign {

class CostModel {
 public:
  /// Record that `spec` took `wall_seconds` (ignored unless finite and > 0).
  void add(const PointSpec& spec, double wall_seconds);
  /// Timings recorded.
  std::size_t samples() const { return samples_; }
  /// Predicted wall seconds of `spec`; < 0 when no timing was recorded.
  double predict(const PointSpec& spec) const;

 private:
  void fit() const;
  using Cell = std::pair<std::string, double>;  // (mesh label, nominal τ)
  std::map<Cell, std::vector<double>> timings_;
  std::size_t samples_ = 0;
  // Fitted lazily (predict after add).
  mutable bool fitted_ = false;
  mutable std::map<Cell, double> log_median_;
  mutable std::map<std::string, double> a_mesh_;
  mutable std::map<double, double> b_tau_;
  mutable double a_mean_ = 0, b_mean_ = 0;
};

/// Estimated seconds until `remaining` points are done by `workers` parallel workers: the predicted costs
/// summed and divided by the workers, but never less than the longest single point. `elapsed` (same size
/// as `remaining`, or empty) holds the seconds each point has already run (0 for those not started).
/// < 0 when the model has no timing.
double estimate_seconds_left(const CostModel& model, const std::vector<const PointSpec*>& remaining,
                             const std::vector<double>& elapsed, unsigned workers);

}  // namespace chanfrac::campaign
