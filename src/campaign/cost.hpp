#pragma once
// Cost model of campaign points: how long a point will take, from the points already computed. Used for
// the ETA of `campaign run` and the time left of `campaign status`.
//
// Point cost varies by more than an order of magnitude across a plan (docs/campaign.md: median ~15 s for
// 20/40 at τ ≥ 0.3 and 8 kg/m², ~85 s for 40/70 at 10 kg/m², 284 s for 30/50 at τ 0.03, with 2
// workers), by mesh (pillar particle count), concentration (the same) and τ (cell area, i.e. rock
// particles, and the crushing of small-τ pillars); E moves it little. An ETA that averages the points
// finished so far is therefore wrong by hours when a run starts with the cheap points. The model here:
//   - the timings are grouped in (mesh, c, τ) cells; a cell's cost is the median of its timings;
//   - a cell with no timing is predicted from log t = a_mesh + g_c + b_τ, fitted by least squares
//     (alternating means, a Gauss–Seidel sweep of the normal equations) to the log medians of the timed
//     cells, so that 40/70 at τ 0.03 is predicted from 40/70 at other τ and the other meshes at τ 0.03;
//   - a mesh, c or τ never timed takes the mean term of that axis; nothing timed at all: unknown.
// With timed cells that fall into disconnected groups (no shared mesh, c or τ) a prediction across the
// groups depends on how the fit splits constants between the axes: rough, never NaN.
// The timings are wall seconds as recorded by the store (PointResult::wall_seconds), which include the
// contention of the run that computed them: an estimate for a run with as many workers per core.
// Not thread-safe (predict fits lazily): callers serialise, as run_pool does under its mutex.
#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <tuple>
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
  using Cell = std::tuple<std::string, double, double>;  // (mesh label, c [kg/m²], nominal τ)
  std::map<Cell, std::vector<double>> timings_;
  std::size_t samples_ = 0;
  // Fitted lazily (predict after add).
  mutable bool fitted_ = false;
  mutable std::map<Cell, double> log_median_;
  mutable std::map<std::string, double> a_mesh_;
  mutable std::map<double, double> g_conc_, b_tau_;
  mutable double a_mean_ = 0, g_mean_ = 0, b_mean_ = 0;
};

/// The pool's time to finish work of `sum_seconds` (one worker) on `workers` workers: the sum divided by
/// the workers, but never less than the longest single point (`longest_seconds`). < 0 stays < 0 (unknown).
inline double makespan_seconds(double sum_seconds, double longest_seconds, unsigned workers) {
  if (sum_seconds < 0) return sum_seconds;
  return std::max(sum_seconds / static_cast<double>(std::max(workers, 1U)), longest_seconds);
}

/// Estimated seconds until `remaining` points are done by `workers` parallel workers: the predicted costs
/// summed and divided by the workers, but never less than the longest single point. `elapsed` (same size
/// as `remaining`, or empty) holds the seconds each point has already run (0 for those not started);
/// a point that has run longer than predicted counts as nearly done (0 left), never negative.
/// < 0 when the model has no timing.
double estimate_seconds_left(const CostModel& model, const std::vector<const PointSpec*>& remaining,
                             const std::vector<double>& elapsed, unsigned workers);

}  // namespace chanfrac::campaign
