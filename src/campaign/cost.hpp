#pragma once
// Cost model of campaign points: how long a point will take, from the points already computed. Used for
// the ETA of `campaign run` and the time left of `campaign status`.
//
// Point cost varies by more than an order of magnitude across a plan (docs/campaign.md: median ~15 s for
// 20/40 at τ ≥ 0.3 and 8 kg/m², ~85 s for 40/70 at 10 kg/m², 284 s for 30/50 at τ 0.03, with 2
// workers), by mesh (pillar particle count), concentration (the same) and τ (cell area, i.e. rock
// particles, and the crushing of small-τ pillars); E moves it little. An ETA that averages the points
// finished so far is therefore wrong by hours when a run starts with the cheap points. The model here:
//   - the timings are grouped in (mesh, c, τ, layout) cells (layout: channel cell or conventional
//     uniform layer); a cell's cost is the median of its timings;
//   - a cell with no timing is predicted from log t = log N + a_mesh + g_c + b_τ + l_layout, fitted by
//     least squares (alternating means, a Gauss–Seidel sweep of the normal equations) to the log medians
//     of the timed cells, so that 40/70 at τ 0.03 is predicted from 40/70 at other τ and the other meshes
//     at τ 0.03. N is the particle count of the point's cell (ParticleCount; dem::estimate_channel_cell
//     for a real plan, particle_count_proxy in channel_point.hpp), 1 without one;
//   - a mesh, c, τ or layout never timed takes the mean term of that axis: with N, cost ∝ particles
//     at the timed levels' mean cost per particle (a 20/40 point predicted from 40/70 points at 1/8 of
//     their particles costs 1/8 of theirs); without N, the mean cost of the timed levels. N changes no
//     prediction of a level that is timed when log N is a sum of per-axis terms, as the resource
//     estimate's proppant count is (c × pillar area(τ) / grain volume(mesh)).
//   - nothing timed at all: unknown.
// With timed cells that fall into disconnected groups (no shared mesh, c or τ) a prediction across the
// groups depends on how the fit splits constants between the axes: rough, never NaN.
// The timings are wall seconds as recorded by the store (PointResult::wall_seconds), which include the
// contention of the run that computed them: an estimate for a run with as many workers per core.
// Not thread-safe (predict fits lazily): callers serialise, as run_pool does under its mutex.
#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "campaign/point.hpp"

namespace chanfrac::campaign {

/// Particle count of a point's cell, the cost proxy of axis levels never timed (> 0 and finite; another
/// value is read as "no proxy for this point", i.e. 1).
using ParticleCount = std::function<double(const PointSpec&)>;

class CostModel {
 public:
  /// Without a particle count: a level never timed takes the mean cost term of its axis.
  CostModel() = default;
  explicit CostModel(ParticleCount particles) : particles_(std::move(particles)) {}
  /// Record that `spec` took `wall_seconds` (ignored unless finite and > 0).
  void add(const PointSpec& spec, double wall_seconds);
  /// Timings recorded.
  std::size_t samples() const { return samples_; }
  /// Predicted wall seconds of `spec`; < 0 when no timing was recorded.
  double predict(const PointSpec& spec) const;
  /// True when some point of `mesh` (either layout) has a timing: its points are predicted from its own.
  bool mesh_timed(const std::string& mesh) const;
  /// True when some conventional (uniform-layer) point has a timing.
  bool conventional_timed() const;
  /// True when the model scales levels never timed by a particle count.
  bool has_particle_count() const { return static_cast<bool>(particles_); }
  /// The particle count of `spec`'s cell (1 without a particle count, or where it gives none).
  double particles(const PointSpec& spec) const;

 private:
  static constexpr std::size_t kAxes = 4;  // mesh, c, τ, layout
  using Levels = std::array<std::string, kAxes>;
  static Levels levels(const PointSpec& spec);
  double log_particles(const PointSpec& spec, const Levels& cell) const;
  void fit() const;

  ParticleCount particles_;
  std::map<Levels, std::vector<double>> timings_;
  std::size_t samples_ = 0;
  mutable std::map<Levels, double> log_particles_;  // per cell: N is the same for every E and seed
  // Fitted lazily (predict after add): per timed cell log(median) − log N; per axis level its term.
  mutable bool fitted_ = false;
  mutable std::map<Levels, double> log_per_particle_;
  mutable std::array<std::map<std::string, double>, kAxes> terms_;
  mutable std::array<double, kAxes> mean_{};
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
