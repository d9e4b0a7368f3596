#pragma once
// Running a campaign (DESIGN.md §8): expand the plan, skip the points the store already holds, run the
// rest on a local thread pool (run_local, here) or across MPI ranks (mpi::run_campaign_mpi in
// mpi_runner.hpp, library campaign_mpi, which builds on this file's pieces), record every point (finished or
// failed) in the store, then assemble and write the table. Which of the two runs is the caller's choice
// (the chanfrac CLI: local threads, and an MPI launch is handed to chanfrac-mpi-campaign); this library
// never links MPI. Results depend only on the points' specs, never on the number of threads or ranks or on
// the order in which points finish.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "campaign/assemble.hpp"
#include "campaign/cost.hpp"
#include "campaign/plan.hpp"
#include "campaign/point.hpp"
#include "campaign/store.hpp"

namespace chanfrac::campaign {

/// Something that happened during a run, reported to RunOptions::on_event.
struct RunEvent {
  enum class Kind {
    recompute,  ///< a torn or foreign store file will be recomputed (message says why)
    started,    ///< a worker began a point
    progress,   ///< the point runner reported progress (fraction, message = its status text)
    finished,   ///< a point finished and is stored
    failed,     ///< a point's runner threw; message is the error, recorded in the store
    aborting,   ///< MPI: this rank is about to MPI_Abort every rank; message is the reason
  };
  Kind kind = Kind::started;
  std::string key;
  std::string message;
  double fraction = 0;   ///< progress of this point in [0, 1]
  std::size_t done = 0;  ///< points of this process's share finished or failed so far
  std::size_t todo = 0;  ///< points in this process's share
  double elapsed_s = 0;  ///< since this process started working
  double eta_s = -1;     ///< estimated seconds left for this share (< 0 while unknown; cost.hpp)
  int rank = 0;          ///< MPI rank (0 without MPI)
  int ranks = 1;         ///< MPI world size (1 without MPI)
};

struct RunOptions {
  unsigned jobs = 1;            ///< worker threads per process (per rank under MPI)
  bool retry_failed = false;    ///< recompute points stored as failed
  bool wait_for_store = false;  ///< another run holds the store's lock: wait for it (else StoreBusy)
  /// Called for every event, serialised (never concurrently); must not throw.
  std::function<void(const RunEvent&)> on_event;
};

struct RunSummary {
  std::size_t total = 0;                ///< points in the plan, conventional ones included
  std::size_t already_done = 0;         ///< found finished (ok or failed) in the store and skipped
  std::size_t computed = 0;             ///< finished in this run (all ranks)
  std::size_t failed = 0;               ///< failed in this run (all ranks)
  std::vector<std::string> recomputed;  ///< torn or foreign files that were redone (problem text)
  int ranks = 1;
  bool root = true;   ///< this process printed/assembled (rank 0 or no MPI)
  Assembly assembly;  ///< valid on the root process
};

/// Run `points` (already filtered) with `jobs` threads, writing each to the store. Thread-safe use of
/// `runner` is required when jobs > 1. A store I/O error (e.g. ENOSPC) is fatal: no new point starts,
/// the workers in flight finish and store their points, the point whose write failed is written once
/// more, then the error is rethrown (std::system_error naming any finished point that could not be
/// stored). Runner exceptions are recorded as failed points. Returns {finished, failed} counts. The ETA of
/// the events comes from `cost` (timings of stored points, cost.hpp), updated with every point finished here;
/// with no timing at all, from the mean time per point finished so far.
struct PoolCounts {
  std::size_t finished = 0;
  std::size_t failed = 0;
};
PoolCounts run_pool(const std::vector<PointSpec>& points, const PointRunner& runner, const Store& store,
                    const std::string& plan_name, unsigned jobs, int rank, int ranks,
                    const std::function<void(const RunEvent&)>& on_event, CostModel cost = {});

/// Split the plan's points into those to run and those already stored; torn/foreign files are listed.
struct Pending {
  std::vector<PointSpec> todo;
  std::size_t already_done = 0;
  std::vector<std::string> recomputed;
  CostModel timings;  ///< wall seconds of the finished (ok) points found in the store
  /// Per point of expand(plan), in its order: the recorded wall seconds of a finished point, else 0 (the
  /// MPI runner broadcasts these so that every rank's ETA uses the store's timings).
  std::vector<double> stored_wall;
};
Pending pending_points(const Plan& plan, const Store& store, bool retry_failed);

/// Remove running markers left by earlier runs: those of dead processes on this host and those of points
/// that are not pending (finished after the marker was written). Call before starting the pending points.
void clear_old_markers(const Store& store, const Pending& pending);

/// Local campaign: take the store's lock (store_lock.hpp; StoreBusy if another run holds it, unless
/// options.wait_for_store), remove the temporaries of dead writers, run the pending points with
/// options.jobs threads, assemble and write the table.
RunSummary run_local(const Plan& plan, const PointRunner& runner, const RunOptions& options);

/// Number of ranks the launcher started, from the environment: OMPI_COMM_WORLD_SIZE (mpirun), PMI_SIZE or
/// PMIX_SIZE (srun, Hydra), or SLURM_NTASKS inside a Slurm job step (SLURM_STEP_ID set); 1 otherwise.
/// A caller that sees more than one rank and runs locally would compute the whole plan once per copy.
int launch_world_size();

/// What `campaign status` shows.
struct CampaignStatus {
  std::size_t total = 0, done = 0, failed = 0, running = 0, left = 0;
  std::vector<std::string> failed_keys;
  std::vector<std::string> failed_messages;   ///< parallel to failed_keys
  std::vector<RunningMarker> running_points;  ///< markers of points not yet finished (stale ones flagged)
  std::vector<std::string> torn;              ///< torn or foreign files (counted in left)
  std::size_t timed = 0;                      ///< finished points whose timing the estimate uses
  /// Predicted wall seconds of the points left (running ones in full), summed: divide by the workers
  /// (cost.hpp); < 0 when no point has a timing yet.
  double seconds_left_one_worker = -1;
  double longest_left = 0;  ///< the costliest single point left [s]
  /// Time left with `workers` workers (makespan_seconds, the rule estimate_seconds_left applies); < 0
  /// unknown.
  double seconds_left(unsigned workers) const {
    return makespan_seconds(seconds_left_one_worker, longest_left, workers);
  }
  struct LeftGroup {
    std::string mesh;
    double tau = 0;
    std::size_t points = 0;
    double seconds = 0;  ///< predicted, summed (one worker)
  };
  std::vector<LeftGroup> left_groups;  ///< the points left by (mesh, τ), costliest first
  /// How the points left of each mesh are estimated (cost.hpp): from the mesh's own stored timings, or,
  /// for a mesh with none, scaled from the stored meshes by particle count.
  struct MeshEstimate {
    std::string mesh;
    std::size_t left = 0;
    bool timed = false;    ///< some point of the mesh is stored with a timing
    double particles = 0;  ///< mean particle count of the plan's points of the mesh; 0 without a count
    double seconds = 0;  ///< predicted seconds of its points left, summed (one worker; running ones in full)
  };
  std::vector<MeshEstimate> meshes;                            ///< per mesh of the plan, in the plan's order
  bool conventional_left = false, conventional_timed = false;  ///< uniform-layer points left / timed
  std::string no_particle_count;  ///< why the estimate has no particle count (empty when it has one)
};
CampaignStatus campaign_status(const Plan& plan);

}  // namespace chanfrac::campaign
