// Local thread pool, pending-point selection, campaign driver and status.
#include "campaign/runner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "campaign/channel_point.hpp"
#include "campaign/store_lock.hpp"
#include "text/utc_time.hpp"

namespace chanfrac::campaign {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

RunEvent event(RunEvent::Kind kind, std::string key, std::string message = {}, double fraction = 0) {
  RunEvent e;
  e.kind = kind;
  e.key = std::move(key);
  e.message = std::move(message);
  e.fraction = fraction;
  return e;
}

/// A point whose runner returned (ok) or threw (error), waiting to be stored.
struct Finished {
  std::size_t index = 0;
  bool ok = false;
  PointResult result;
  std::string error;
};

void store_finished(const Store& store, const std::string& plan_name, const Finished& d) {
  if (d.ok) {
    store.write_ok(d.result, plan_name);
  } else {
    store.write_failed(d.result.spec, plan_name, d.error);
  }
  store.clear_running(d.result.spec.key());
}

template <class Emit>
void count_finished(const Finished& d, PoolCounts& counts, CostModel& cost, Emit& emit) {
  const std::string key = d.result.spec.key();
  if (d.ok) {
    cost.add(d.result.spec, d.result.wall_seconds);
    ++counts.finished;
    emit(event(RunEvent::Kind::finished, key, {}, 1.0));
  } else {
    ++counts.failed;
    emit(event(RunEvent::Kind::failed, key, d.error, 1.0));
  }
}

/// After a store failure, once every worker has stopped: try each unstored point once more (the space the
/// other workers' markers held is free again, or the condition was transient), then throw the first
/// failure, saying which finished points are stored and which could not be. `counted` is called for every
/// point stored here.
template <class Counted>
[[noreturn]] void finish_unstored(const Store& store, const std::string& plan_name,
                                  std::vector<Finished>& unstored, const std::exception_ptr& fatal,
                                  Counted&& counted) {
  std::vector<std::string> lost;
  std::size_t kept = 0;
  for (const Finished& d : unstored) {
    try {
      store_finished(store, plan_name, d);
      counted(d);
      ++kept;
    } catch (...) {
      lost.push_back(d.result.spec.key());
    }
  }
  const std::string what = lost.empty()
                               ? fmt::format("{} finished point(s) stored on a second attempt", kept)
                               : fmt::format("finished point(s) NOT stored: {}", fmt::join(lost, ", "));
  try {
    std::rethrow_exception(fatal);
  } catch (const std::system_error& e) {
    throw std::system_error(e.code(), fmt::format("{}; the run stopped after the points in flight were "
                                                  "stored ({})",
                                                  e.what(), what));
  }
}

}  // namespace

PoolCounts run_pool(const std::vector<PointSpec>& points, const PointRunner& runner, const Store& store,
                    const std::string& plan_name, unsigned jobs, int rank, int ranks,
                    const std::function<void(const RunEvent&)>& on_event, CostModel cost) {
  if (jobs < 1) throw std::invalid_argument(fmt::format("jobs = {} must be at least 1", jobs));
  if (points.empty()) return {};
  store.create();
  const auto t0 = Clock::now();
  std::mutex mu;  // guards counts, fatal and on_event
  PoolCounts counts;
  std::exception_ptr fatal;
  std::vector<Finished> unstored;  // finished points whose store write failed (guarded by mu)
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const unsigned n = static_cast<unsigned>(std::min<std::size_t>(jobs, points.size()));
  // Per point (guarded by mu): not started / running since started_at / done; for the ETA.
  enum : char { kWaiting, kRunning, kDone };
  std::vector<char> state(points.size(), kWaiting);
  std::vector<Clock::time_point> started_at(points.size());

  auto emit = [&](RunEvent e) {  // called with mu held
    e.rank = rank;
    e.ranks = ranks;
    e.done = counts.finished + counts.failed;
    e.todo = points.size();
    e.elapsed_s = seconds_since(t0);
    if (cost.samples() > 0) {
      std::vector<const PointSpec*> left;
      std::vector<double> ran;
      const auto now = Clock::now();
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (state[i] == kDone) continue;
        left.push_back(&points[i]);
        ran.push_back(state[i] == kRunning ? std::chrono::duration<double>(now - started_at[i]).count()
                                           : 0.0);
      }
      e.eta_s = estimate_seconds_left(cost, left, ran, n);
    } else {
      e.eta_s = e.done > 0 ? e.elapsed_s / static_cast<double>(e.done) * static_cast<double>(e.todo - e.done)
                           : -1.0;
    }
    if (on_event) on_event(e);
  };

  auto work = [&] {
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= points.size()) return;
      const PointSpec& spec = points[i];
      const std::string key = spec.key();
      try {
        store.mark_running(key);
      } catch (...) {
        std::lock_guard lock(mu);
        if (!fatal) fatal = std::current_exception();
        stop = true;
        return;
      }
      {
        std::lock_guard lock(mu);
        state[i] = kRunning;
        started_at[i] = Clock::now();
        emit(event(RunEvent::Kind::started, key));
      }
      auto last_progress = Clock::now();
      const Progress progress = [&](double fraction, const std::string& status) {
        // Runners may report every step, from any thread: forward at most four times a second per point.
        std::lock_guard lock(mu);
        if (seconds_since(last_progress) < 0.25) return;
        last_progress = Clock::now();
        emit(event(RunEvent::Kind::progress, key, status, fraction));
      };
      const auto started = Clock::now();
      PointResult result;
      result.spec = spec;
      std::string error;
      bool ok = false;
      try {
        result = runner(spec, progress);
        ok = true;
      } catch (const std::exception& e) {
        error = e.what();
      } catch (...) {
        error = "unknown exception";
      }
      if (ok) {
        result.spec = spec;  // the store identifies the point by the spec that was asked for
        if (!(result.wall_seconds > 0)) result.wall_seconds = seconds_since(started);
      }
      Finished done{i, ok, std::move(result), std::move(error)};
      try {
        store_finished(store, plan_name, done);
      } catch (...) {
        // A store failure (e.g. ENOSPC) stops new points; the workers still busy finish and store theirs,
        // and this point is tried once more when they are done (finish_unstored).
        std::lock_guard lock(mu);
        if (!fatal) fatal = std::current_exception();
        stop = true;
        unstored.push_back(std::move(done));
        return;
      }
      std::lock_guard lock(mu);
      state[i] = kDone;
      count_finished(done, counts, cost, emit);
    }
  };

  if (n == 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (unsigned w = 0; w < n; ++w) pool.emplace_back(work);
  }  // jthreads join here
  if (fatal)
    finish_unstored(store, plan_name, unstored, fatal, [&](const Finished& d) {
      state[d.index] = kDone;
      count_finished(d, counts, cost, emit);
    });
  return counts;
}

Pending pending_points(const Plan& plan, const Store& store, bool retry_failed) {
  Pending out;
  out.timings = plan_cost_model(plan);
  for (PointSpec& spec : expand(plan)) {
    const Lookup l = store.lookup(spec);
    out.stored_wall.push_back(0.0);
    switch (l.state) {
      case Lookup::State::ok:
        ++out.already_done;
        out.timings.add(spec, l.point.result.wall_seconds);
        out.stored_wall.back() = l.point.result.wall_seconds;
        break;
      case Lookup::State::failed:
        if (retry_failed) {
          out.todo.push_back(std::move(spec));
        } else {
          ++out.already_done;
        }
        break;
      case Lookup::State::torn:
      case Lookup::State::foreign:
        out.recomputed.push_back(l.problem);
        out.todo.push_back(std::move(spec));
        break;
      case Lookup::State::missing:
        out.todo.push_back(std::move(spec));
        break;
    }
  }
  // [[priority]] groups first, each in table order (the sort is stable).
  std::stable_sort(out.todo.begin(), out.todo.end(), [&plan](const PointSpec& a, const PointSpec& b) {
    return plan.priority_rank(a) < plan.priority_rank(b);
  });
  return out;
}

void clear_old_markers(const Store& store, const Pending& pending) {
  std::set<std::string> todo;
  for (const auto& p : pending.todo) todo.insert(p.key());
  for (const RunningMarker& m : store.running()) {
    if (m.stale || todo.count(m.key) == 0) store.clear_running(m.key);
  }
}

RunSummary run_local(const Plan& plan, const PointRunner& runner, const RunOptions& options) {
  const StoreLock lock(plan.store, options.wait_for_store);
  const Store store(plan.store);
  store.remove_temporaries(true);  // we hold the lock: no other run is writing
  Pending pending = pending_points(plan, store, options.retry_failed);
  clear_old_markers(store, pending);
  if (options.on_event) {
    for (const auto& why : pending.recomputed) {
      RunEvent e = event(RunEvent::Kind::recompute, {}, why);
      e.todo = pending.todo.size();
      options.on_event(e);
    }
  }
  const PoolCounts counts = run_pool(pending.todo, runner, store, plan.name, options.jobs, 0, 1,
                                     options.on_event, std::move(pending.timings));
  RunSummary s;
  s.total = plan.total_point_count();
  s.already_done = pending.already_done;
  s.computed = counts.finished;
  s.failed = counts.failed;
  s.recomputed = std::move(pending.recomputed);
  s.assembly = assemble_and_write(plan, store);
  return s;
}

int launch_world_size() {
  auto env = [](const char* name) -> long {
    const char* v = std::getenv(name);
    if (v == nullptr || *v == '\0') return 0;
    char* end = nullptr;
    const long n = std::strtol(v, &end, 10);
    return (end != nullptr && *end == '\0') ? n : 0;
  };
  long n = std::max({env("OMPI_COMM_WORLD_SIZE"), env("PMI_SIZE"), env("PMIX_SIZE")});
  if (n == 0 && std::getenv("SLURM_STEP_ID") != nullptr) n = env("SLURM_NTASKS");
  return static_cast<int>(std::max(1L, std::min(n, 1L << 30)));
}

namespace {

/// The time left of `st` from `timings` (cost.hpp) for the points `left`.
void estimate_time_left(CampaignStatus& st, const CostModel& timings,
                        const std::vector<const PointSpec*>& left) {
  st.timed = timings.samples();
  if (st.timed > 0) {
    // A point running on a live process has already spent the time since its marker was written.
    std::map<std::string, double> running_for;
    const auto now = static_cast<double>(std::time(nullptr));
    for (const RunningMarker& m : st.running_points) {
      const double t0 = text::utc_seconds(m.started_utc);
      if (!m.stale && t0 > 0 && now >= t0) running_for[m.key] = now - t0;
    }
    std::vector<double> elapsed;
    for (const PointSpec* p : left) {
      const auto r = running_for.find(p->key());
      elapsed.push_back(r != running_for.end() ? r->second : 0.0);
    }
    st.seconds_left_one_worker = estimate_seconds_left(timings, left, elapsed, 1);
    std::map<std::pair<std::string, double>, CampaignStatus::LeftGroup> groups;
    for (std::size_t i = 0; i < left.size(); ++i) {
      const PointSpec* p = left[i];
      const double t = std::max(timings.predict(*p) - elapsed[i], 0.0);
      st.longest_left = std::max(st.longest_left, t);
      auto& g = groups[{p->mesh, p->tau}];
      g.mesh = p->mesh;
      g.tau = p->tau;
      g.points += 1;
      g.seconds += t;
    }
    for (auto& [k, g] : groups) st.left_groups.push_back(g);
    std::stable_sort(st.left_groups.begin(), st.left_groups.end(),
                     [](const auto& a, const auto& b) { return a.seconds > b.seconds; });
  }
}

/// How the points left of each mesh are estimated (CampaignStatus::meshes).
void mesh_estimates(CampaignStatus& st, const CostModel& timings, const std::vector<PointSpec>& all,
                    const std::vector<const PointSpec*>& left) {
  std::map<std::string, std::size_t> index, points;
  for (const PointSpec& p : all) {
    if (index.emplace(p.mesh, st.meshes.size()).second)
      st.meshes.push_back({.mesh = p.mesh, .timed = timings.mesh_timed(p.mesh)});
    auto& m = st.meshes[index[p.mesh]];
    if (timings.has_particle_count()) m.particles += timings.particles(p);
    points[p.mesh] += 1;
  }
  st.conventional_timed = timings.conventional_timed();
  for (auto& m : st.meshes) m.particles /= static_cast<double>(points[m.mesh]);
  for (const PointSpec* p : left) {
    st.meshes[index[p->mesh]].left += 1;
    st.meshes[index[p->mesh]].seconds += std::max(timings.predict(*p), 0.0);
    st.conventional_left = st.conventional_left || p->conventional();
  }
}

}  // namespace

CampaignStatus campaign_status(const Plan& plan) {
  const Store store(plan.store);
  CampaignStatus st;
  std::set<std::string> unfinished;
  const std::vector<PointSpec> all = expand(plan);
  std::vector<const PointSpec*> left;
  CostModel timings = plan_cost_model(plan, &st.no_particle_count);
  for (const PointSpec& spec : all) {
    ++st.total;
    const Lookup l = store.lookup(spec);
    switch (l.state) {
      case Lookup::State::ok:
        ++st.done;
        timings.add(spec, l.point.result.wall_seconds);
        break;
      case Lookup::State::failed:
        ++st.failed;
        st.failed_keys.push_back(spec.key());
        st.failed_messages.push_back(l.point.message);
        break;
      case Lookup::State::torn:
      case Lookup::State::foreign:
        st.torn.push_back(l.problem);
        [[fallthrough]];
      case Lookup::State::missing:
        ++st.left;
        unfinished.insert(spec.key());
        left.push_back(&spec);
        break;
    }
  }
  if (std::filesystem::is_directory(plan.store)) {
    for (RunningMarker& m : store.running()) {
      if (unfinished.count(m.key) == 0) continue;  // finished, or not this plan's point
      if (!m.stale) ++st.running;
      st.running_points.push_back(std::move(m));
    }
  }
  estimate_time_left(st, timings, left);
  mesh_estimates(st, timings, all, left);
  return st;
}

}  // namespace chanfrac::campaign
