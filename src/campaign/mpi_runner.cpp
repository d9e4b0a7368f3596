// MPI campaign: rank 0 scans the store and broadcasts the pending indices; static round-robin over ranks.
#include "campaign/mpi_runner.hpp"

// The C++ bindings are deprecated and not linked; only the C API is used.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <fmt/format.h>
#include <cstdint>
#include <exception>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "campaign/channel_point.hpp"
#include "campaign/store_lock.hpp"

namespace chanfrac::campaign::mpi {
namespace {

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(fmt::format("MPI error {} in {}", rc, what));
}

/// Tell the user why before MPI_Abort ends every rank (the library does not print: the CLI's on_event
/// does), then abort. MPI_Abort's own message only gives the error code.
[[noreturn]] void abort_all(const RunOptions& options, int rank, int size, const std::exception& e) {
  if (options.on_event) {
    RunEvent ev;
    ev.kind = RunEvent::Kind::aborting;
    ev.message = e.what();
    ev.rank = rank;
    ev.ranks = size;
    options.on_event(ev);
  }
  MPI_Abort(MPI_COMM_WORLD, 3);
  std::terminate();  // MPI_Abort does not return
}

/// Finalises MPI on every exit path of run_campaign_mpi.
struct Session {
  Session() {
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  }
  ~Session() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized == 0) MPI_Finalize();
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

}  // namespace

RunSummary run_campaign_mpi(const Plan& plan, const PointRunner& runner, const RunOptions& options) {
  Session session;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) {
    // srun without an MPI plugin starts N singletons: each would run the whole plan into the same store.
    if (launch_world_size() > 1) {
      throw std::runtime_error(fmt::format(
          "launched as {} tasks, but MPI sees a world of 1 rank: the launcher did not wire MPI up (with "
          "Slurm "
          "use `srun --mpi=pmix`, or set MpiDefault=pmix); refusing to run the whole plan once per task",
          launch_world_size()));
    }
    return run_local(plan, runner, options);
  }

  const Store store(plan.store);
  const auto all = expand(plan);
  RunSummary summary;
  summary.total = all.size();
  summary.ranks = size;
  summary.root = rank == 0;

  // Rank 0 decides what is pending; everyone gets the same list, so the split cannot disagree.
  std::vector<std::uint64_t> pending_index;
  std::uint64_t already_done = 0;
  std::vector<double> stored_wall(all.size(), 0.0);  // the store's timings, for every rank's ETA
  std::optional<StoreLock> lock;  // rank 0 holds the store for the rank group until the table is written
  if (rank == 0) {
    try {
      lock.emplace(plan.store, options.wait_for_store);
      store.remove_temporaries(true);  // before any rank of this group writes
      Pending p = pending_points(plan, store, options.retry_failed);
      clear_old_markers(store, p);
      already_done = p.already_done;
      stored_wall = std::move(p.stored_wall);
      summary.recomputed = std::move(p.recomputed);
      // p.todo is in run order ([[priority]] first): map each key to its index in the expansion.
      std::map<std::string, std::size_t> index_of;
      for (std::size_t i = 0; i < all.size(); ++i) index_of.emplace(all[i].key(), i);
      for (const PointSpec& t : p.todo) pending_index.push_back(index_of.at(t.key()));
      if (options.on_event) {
        for (const auto& why : summary.recomputed) {
          RunEvent e;
          e.kind = RunEvent::Kind::recompute;
          e.message = why;
          e.todo = p.todo.size();
          e.ranks = size;
          options.on_event(e);
        }
      }
    } catch (const std::exception& e) {
      abort_all(options, rank, size, e);
    }
  }
  std::uint64_t header[2] = {pending_index.size(), already_done};
  check(MPI_Bcast(header, 2, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  pending_index.resize(header[0]);
  if (header[0] > 0) {
    check(MPI_Bcast(pending_index.data(), static_cast<int>(header[0]), MPI_UINT64_T, 0, MPI_COMM_WORLD),
          "MPI_Bcast");
  }
  summary.already_done = header[1];
  if (!all.empty()) {
    check(MPI_Bcast(stored_wall.data(), static_cast<int>(all.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD),
          "MPI_Bcast");
  }
  CostModel timings = plan_cost_model(plan);
  for (std::size_t i = 0; i < all.size(); ++i) timings.add(all[i], stored_wall[i]);

  std::vector<PointSpec> mine;
  for (std::size_t j = static_cast<std::size_t>(rank); j < pending_index.size();
       j += static_cast<std::size_t>(size)) {
    mine.push_back(all[pending_index[j]]);
  }
  PoolCounts counts;
  std::exception_ptr store_error;  // this rank's store failed (e.g. ENOSPC): the other ranks carry on
  try {
    counts = run_pool(mine, runner, store, plan.name, options.jobs, rank, size, options.on_event,
                      std::move(timings));
  } catch (const std::system_error&) {
    store_error = std::current_exception();
  } catch (const std::exception& e) {
    abort_all(options, rank, size, e);
  }
  std::uint64_t local[3] = {counts.finished, counts.failed, store_error ? 1u : 0u}, total[3] = {0, 0, 0};
  check(MPI_Allreduce(local, total, 3, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
  summary.computed = total[0];
  summary.failed = total[1];
  // Every rank's files are renamed into place (and fsync'ed) before it reaches the barrier.
  check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
  if (total[2] > 0) {
    // Every other rank has stored all of its points; no table from an incomplete store.
    if (store_error) std::rethrow_exception(store_error);
    throw std::system_error(std::make_error_code(std::errc::io_error),
                            fmt::format("{} of {} MPI ranks could not write to the store {} (their messages "
                                        "name the cause); the other ranks stored all their points",
                                        total[2], size, plan.store.string()));
  }
  std::exception_ptr assembly_error;
  if (rank == 0) {
    try {
      summary.assembly = assemble_and_write(plan, store);
    } catch (...) {
      assembly_error = std::current_exception();  // rethrown after the barrier so no rank waits forever
    }
  }
  check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
  if (assembly_error) std::rethrow_exception(assembly_error);
  return summary;
}

}  // namespace chanfrac::campaign::mpi
