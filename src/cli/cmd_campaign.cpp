// `chanfrac campaign run|status|assemble|list PLAN.toml`: the offline table generator (DESIGN.md §8).
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <tuple>

#include "campaign/assemble.hpp"
#include "campaign/channel_point.hpp"
#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
#include "cli/campaign_command.hpp"
#include "commands.hpp"

namespace chanfrac::cli {
namespace {

namespace cp = chanfrac::campaign;

struct CampaignOptions {
  std::string plan;
  std::string out;    ///< overrides the plan's output table
  std::string store;  ///< overrides the plan's store directory
  unsigned jobs = 1;
  bool retry_failed = false;
  bool no_mpi = false;
  bool wait_for_store = false;
};

cp::Plan load(const CampaignOptions& o) {
  cp::Plan p = cp::load_plan(o.plan);
  if (!o.out.empty()) {
    p.output = o.out;
    // The full grid goes beside it (T.h5 -> T-grid.h5), never over the plan's shipped grid file.
    if (!p.output_grid.empty()) p.output_grid = chanfrac::surrogate::sibling_table(p.output, "grid");
    // Per-mesh tables too (T.h5 -> T-{mesh}.h5), never over the plan's shipped ones.
    if (!p.output_per_mesh.empty())
      p.output_per_mesh = chanfrac::surrogate::sibling_table(p.output, "{mesh}").string();
  }
  if (!o.store.empty()) p.store = o.store;
  return p;
}

std::string duration(double s) {
  if (!(s >= 0)) return "?";
  const auto t = static_cast<long>(std::lround(s));
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

/// Renders run events: one updating line on a terminal, one log line per finished point otherwise.
class ProgressView {
 public:
  ProgressView() : tty_(::isatty(::fileno(stderr)) == 1) {}

  void operator()(const cp::RunEvent& e) {
    using K = cp::RunEvent::Kind;
    const std::string who = e.ranks > 1 ? fmt::format("[rank {}/{}] ", e.rank, e.ranks) : "";
    if (e.kind == K::recompute) {
      line(fmt::format("{}recomputing: {}", who, e.message));
      return;
    }
    if (e.kind == K::aborting) {
      line(fmt::format("chanfrac: {}stopping every MPI rank: {}", who, e.message));
      return;
    }
    if (e.kind == K::failed) failed_ += 1;
    const std::string count = fmt::format("{}/{} points{}", e.done, e.todo,
                                          failed_ > 0 ? fmt::format(" ({} failed)", failed_) : "");
    const std::string eta = e.eta_s >= 0 ? "ETA " + duration(e.eta_s) : "ETA ?";
    if (e.kind == K::failed) {
      line(fmt::format("{}{} FAILED {}: {}", who, count, e.key, e.message));
    } else if (e.kind == K::finished && !tty_) {
      line(fmt::format("{}{} done {} (elapsed {}, {})", who, count, e.key, duration(e.elapsed_s), eta));
    }
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (e.kind == K::progress && now - last_draw_ < std::chrono::milliseconds(200)) return;
    last_draw_ = now;
    std::string status = e.kind == K::progress
                             ? fmt::format("{} {:.0f}% {}", e.key, 100.0 * e.fraction, e.message)
                             : fmt::format("{} {}", e.key,
                                           e.kind == K::started  ? "started"
                                           : e.kind == K::failed ? "failed"
                                                                 : "done");
    std::string text = fmt::format("{}{}  {}  {}", who, count, eta, status);
    if (text.size() > 150) text.resize(150);
    fmt::print(stderr, "\r\033[K{}", text);
    std::fflush(stderr);
    drawn_ = true;
  }

  void finish() {
    if (drawn_) fmt::print(stderr, "\n");
    drawn_ = false;
  }

 private:
  void line(const std::string& text) {
    if (drawn_) fmt::print(stderr, "\r\033[K");
    fmt::print(stderr, "{}\n", text);
    std::fflush(stderr);
    drawn_ = false;
  }
  bool tty_;
  bool drawn_ = false;
  std::size_t failed_ = 0;
  std::chrono::steady_clock::time_point last_draw_{};
};

void print_assembly(const cp::Plan& plan, const cp::Assembly& a) {
  fmt::print("table {}: {}/{} nodes valid, {} closed; points ok {}, failed {}, missing {}\n",
             plan.output.string(), a.valid_nodes, a.nodes, a.closed_nodes, a.points_ok, a.points_failed,
             a.points_missing);
  if (a.conventional_nodes > 0) {
    fmt::print("  conventional reference: {}/{} nodes valid, {} closed\n", a.conventional_valid_nodes,
               a.conventional_nodes, a.conventional_closed_nodes);
  }
  for (const auto& k : a.failed_keys) fmt::print("  failed: {}\n", k);
  if (!a.rock_failures.empty()) {
    const auto& f = a.rock_failures.front();
    fmt::print("  rock plates broke bonds in {} of {} finished point(s), e.g. {} ({} bonds, from {} MPa)\n",
               a.rock_failures.size(), a.points_ok, f.key, f.count, f.first_stress_Pa * 1e-6);
  }
  if (a.rock_failures_unknown > 0) {
    fmt::print("  rock plate failures not recorded (point format 1) in {} point(s)\n",
               a.rock_failures_unknown);
  }
  if (!a.closures.empty()) {
    // By (mesh, c, τ): the range of closing stresses.
    std::map<std::tuple<std::string, double, double>, std::pair<double, double>> by;
    for (const auto& c : a.closures) {
      auto [it, fresh] =
          by.try_emplace({c.mesh, c.concentration_kg_m2, c.tau}, c.closed_at_Pa, c.closed_at_Pa);
      it->second.first = std::min(it->second.first, c.closed_at_Pa);
      it->second.second = std::max(it->second.second, c.closed_at_Pa);
    }
    fmt::print(
        "  fracture closed (plate faces met over the crushed pillar; higher stages not loaded) in {} "
        "point(s):\n",
        a.closures.size());
    for (const auto& [g, r] : by) {
      fmt::print("    {} c {:g} kg/m^2 tau {:g}: at {} MPa\n", std::get<0>(g), std::get<1>(g), std::get<2>(g),
                 r.first == r.second ? fmt::format("{:g}", r.first * 1e-6)
                                     : fmt::format("{:g}-{:g}", r.first * 1e-6, r.second * 1e-6));
    }
  }
  if (!a.outside_model.empty()) {
    // By (mesh, c, τ): points, the first such stage, the recorded porosity and w_f ranges there.
    struct Range {
      std::size_t points = 0;
      double s_lo = 1e300, s_hi = -1e300, phi_lo = 1e300, phi_hi = -1e300, w_lo = 1e300, w_hi = -1e300;
    };
    std::map<std::tuple<std::string, double, double>, Range> by;
    for (const auto& o : a.outside_model) {
      Range& r = by[{o.mesh, o.concentration_kg_m2, o.tau}];
      r.points += 1;
      r.s_lo = std::min(r.s_lo, o.first_stress_Pa), r.s_hi = std::max(r.s_hi, o.first_stress_Pa);
      r.phi_lo = std::min(r.phi_lo, o.porosity), r.phi_hi = std::max(r.phi_hi, o.porosity);
      r.w_lo = std::min(r.w_lo, o.channel_aperture_m), r.w_hi = std::max(r.w_hi, o.channel_aperture_m);
    }
    const auto span = [](double lo, double hi, double scale) {
      return lo == hi ? fmt::format("{:.3g}", lo * scale)
                      : fmt::format("{:.3g} to {:.3g}", lo * scale, hi * scale);
    };
    fmt::print(
        "  stages outside the conductivity model (porosity not in (0, 1) or w_f <= 0: those nodes are "
        "invalid) in {} point(s), e.g. {}:\n",
        a.outside_model.size(), a.outside_model.front().key);
    for (const auto& [g, r] : by) {
      fmt::print("    {} c {:g} kg/m^2 tau {:g}: {} point(s), first at {} MPa, porosity {}, w_f {} mm\n",
                 std::get<0>(g), std::get<1>(g), std::get<2>(g), r.points, span(r.s_lo, r.s_hi, 1e-6),
                 span(r.phi_lo, r.phi_hi, 1), span(r.w_lo, r.w_hi, 1e3));
    }
  }
  if (!a.trimmed.empty()) fmt::print("  {} (fully valid sub-grid): {}\n", plan.output.string(), a.trimmed);
  for (const auto& pm : a.per_mesh) {
    fmt::print("  {} (for {}): {}\n", pm.file.string(), pm.mesh, pm.shape);
  }
  for (const auto& u : a.unreadable)
    fmt::print("  unreadable point file (corrupt or foreign; `campaign run` recomputes it): {}\n", u);
  if (!a.missing_keys.empty()) {
    fmt::print("  missing: {} point(s), e.g. {} (run `chanfrac campaign run {}`)\n", a.missing_keys.size(),
               a.missing_keys.front(), plan.source);
  }
}

/// The same run for chanfrac-mpi-campaign: the plan and the options given.
std::vector<std::string> mpi_arguments(const CampaignOptions& o) {
  std::vector<std::string> a{o.plan, "--jobs", std::to_string(o.jobs)};
  if (!o.out.empty()) a.insert(a.end(), {"--out", o.out});
  if (!o.store.empty()) a.insert(a.end(), {"--store", o.store});
  if (o.retry_failed) a.emplace_back("--retry-failed");
  return a;
}

void run_run(const CampaignOptions& o, const CampaignBackend& backend) {
  if (o.jobs < 1) throw std::invalid_argument(fmt::format("--jobs {} must be at least 1", o.jobs));
  if (backend.hand_mpi_launch_over && !o.no_mpi && cp::launch_world_size() > 1) {
    exec_mpi_campaign(mpi_arguments(o));  // does not return
  }
  const cp::Plan plan = load(o);
  auto view = std::make_shared<ProgressView>();
  cp::RunOptions ro{.jobs = o.jobs,
                    .retry_failed = o.retry_failed,
                    .wait_for_store = o.wait_for_store,
                    .on_event = [view](const cp::RunEvent& e) { (*view)(e); }};
  const cp::RunSummary s = backend.run(plan, cp::channel_cell_runner(plan), ro);
  view->finish();
  if (!s.root) return;
  fmt::print("campaign {}: {} points, {} already in {}, {} computed, {} failed in this run{}\n", plan.name,
             s.total, s.already_done, plan.store.string(), s.computed, s.failed,
             s.ranks > 1 ? fmt::format(" ({} MPI ranks)", s.ranks) : "");
  for (const auto& r : s.recomputed) fmt::print("  recomputed {}\n", r);
  print_assembly(plan, s.assembly);
  if (s.assembly.points_failed > 0 || s.assembly.points_missing > 0) {
    std::fflush(stdout);  // the summary before main's error line, also when both go to one file
    throw UserError{
        fmt::format("{} point(s) failed; their nodes are marked invalid (see `chanfrac campaign status {}`)",
                    s.assembly.points_failed + s.assembly.points_missing, o.plan),
        1};
  }
}

/// `status` and `assemble` read the store: a store that does not exist is bad input, not "0 done".
void require_store(const CampaignOptions& o, const cp::Plan& plan) {
  if (std::filesystem::is_directory(plan.store)) return;
  const std::string from = o.store.empty() ? fmt::format("the store of plan {}", o.plan) : "--store";
  throw UserError{fmt::format(
      "{} '{}' does not exist or is not a directory{}", from, plan.store.string(),
      o.store.empty() ? fmt::format("; run `chanfrac campaign run {}` first", o.plan) : std::string{})};
}

/// Which meshes the time left comes from and which are extrapolated, and how (cost.hpp).
void print_mesh_estimates(const cp::CampaignStatus& st) {
  std::vector<std::string> own, scaled;
  const auto particles = [](const cp::CampaignStatus::MeshEstimate& m) {
    return fmt::format(
        " ({}{} point(s) left, ~{} each)",
        m.particles > 0 ? fmt::format("~{:.0f} particles a point, ", m.particles) : std::string{}, m.left,
        duration(m.seconds / static_cast<double>(m.left)));
  };
  for (const auto& m : st.meshes) {
    if (m.left == 0) continue;
    (m.timed ? own : scaled).push_back(m.mesh + particles(m));
  }
  if (!own.empty()) fmt::print("  from their own stored points: {}\n", fmt::join(own, ", "));
  if (!scaled.empty()) {
    fmt::print(
        "  no stored point, extrapolated: {}; {}\n", fmt::join(scaled, ", "),
        st.no_particle_count.empty()
            ? "cost taken proportional to the particle count (dem_engine/resource_estimate.hpp) at "
              "the stored meshes' cost per particle"
            : fmt::format("at the stored meshes' mean cost (no particle count: {})", st.no_particle_count));
  }
  if (st.conventional_left && !st.conventional_timed) {
    fmt::print(
        "  conventional points: none stored, estimated as the channel-cell points of the same mesh, c and "
        "tau (the same proppant mass)\n");
  }
}

void run_status(const CampaignOptions& o) {
  const cp::Plan plan = load(o);
  require_store(o, plan);
  const cp::CampaignStatus st = cp::campaign_status(plan);
  fmt::print("plan {} ({}), store {}\n", plan.name, plan.source, plan.store.string());
  fmt::print("points {}: done {}, running {}, failed {}, left {}\n", st.total, st.done, st.running, st.failed,
             st.left);
  for (const auto& m : st.running_points) {
    fmt::print("  running: {} (pid {} on {}, since {}){}\n", m.key, m.pid, m.host, m.started_utc,
               m.stale ? " -- stale: that process is gone" : "");
  }
  for (std::size_t i = 0; i < st.failed_keys.size(); ++i) {
    fmt::print("  failed: {}: {}\n", st.failed_keys[i], st.failed_messages[i]);
  }
  for (const auto& t : st.torn) fmt::print("  unreadable (will be recomputed): {}\n", t);
  if (st.left > 0 && st.seconds_left_one_worker >= 0) {
    // cost.hpp: per-(mesh, c, τ, layout) medians of the stored timings, a log-additive fit for the cells
    // not yet timed, scaled by particle count for the levels (meshes, ...) never timed.
    const auto with = [&st](unsigned w) { return duration(st.seconds_left(w)); };
    const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
    fmt::print(
        "time left, estimated from the timings of {} stored point(s), as recorded (i.e. at the load of "
        "the runs that computed them): {} with 1 worker, {} with 2{}\n",
        st.timed, with(1), with(2), cores > 2 ? fmt::format(", {} with {}", with(cores), cores) : "");
    for (std::size_t i = 0; i < st.left_groups.size() && i < 6; ++i) {
      const auto& g = st.left_groups[i];
      fmt::print("  {:>5.1f} % of it: {} point(s) {} tau {:g} (~{} each)\n",
                 100.0 * g.seconds / st.seconds_left_one_worker, g.points, g.mesh, g.tau,
                 duration(g.seconds / static_cast<double>(g.points)));
    }
    print_mesh_estimates(st);
  }
}

void run_assemble(const CampaignOptions& o) {
  const cp::Plan plan = load(o);
  require_store(o, plan);
  const cp::Assembly a = cp::assemble_and_write(plan, cp::Store(plan.store));
  print_assembly(plan, a);
  if (a.points_failed > 0 || a.points_missing > 0) {
    std::fflush(stdout);
    throw UserError{fmt::format("table written with {} hole(s)", a.nodes - a.valid_nodes - a.closed_nodes),
                    1};
  }
}

void run_list(const CampaignOptions& o) {
  const cp::Plan plan = load(o);
  (void)cp::channel_cell_runner(plan);  // the checks `campaign run` makes: a plan list accepts, run accepts
  for (const auto& p : cp::expand(plan)) fmt::print("{}\n", p.key());
  fmt::print(stderr, "{} points{}, {} stages each\n", plan.total_point_count(),
             plan.conventional_point_count() > 0
                 ? fmt::format(" ({} channel-cell, {} conventional)", plan.point_count(),
                               plan.conventional_point_count())
                 : std::string{},
             plan.stages_Pa.size());
}

/// The plan argument and --store of every campaign command.
void add_plan_options(CLI::App* sub, const std::shared_ptr<CampaignOptions>& opt) {
  sub->add_option("plan", opt->plan, "Campaign plan (TOML), e.g. data/plans/default.toml")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--store", opt->store, "Store directory (overrides the plan's `store`)");
}

void add_run_options(CLI::App* run, const std::shared_ptr<CampaignOptions>& opt,
                     const CampaignBackend& backend) {
  add_plan_options(run, opt);
  run->add_option("--jobs,-j", opt->jobs, "Worker threads (per MPI rank under mpirun/srun)")
      ->capture_default_str();
  run->add_option(
      "--out", opt->out,
      "Table file (overrides the plan's `output`; a trimmed plan's full grid goes to T-grid.h5 beside it)");
  run->add_flag("--retry-failed", opt->retry_failed, "Recompute points stored as failed");
  run->add_flag("--wait", opt->wait_for_store,
                "If another run holds the store's lock, wait for it to finish instead of refusing (exit 3)");
  if (backend.hand_mpi_launch_over) {
    run->add_flag("--no-mpi", opt->no_mpi,
                  "Ignore an MPI launch environment and run locally (else an mpirun/srun launch runs "
                  "chanfrac-mpi-campaign)");
  }
  run->callback([opt, backend] { run_run(*opt, backend); });
}

constexpr const char* run_examples =
    "Examples:\n"
    "  chanfrac campaign run data/plans/ci.toml --jobs 2\n"
    "  mpirun -np 4 chanfrac-mpi-campaign data/plans/default.toml    (or: mpirun -np 4 chanfrac campaign run "
    "...)\n"
    "  PLAN=data/plans/ci.toml sbatch --ntasks=2 tools/slurm/campaign.sbatch";

}  // namespace

void setup_campaign_run(CLI::App& cmd, const CampaignBackend& backend) {
  add_run_options(&cmd, std::make_shared<CampaignOptions>(), backend);
  cmd.footer(
      "Examples:\n"
      "  mpirun -np 4 chanfrac-mpi-campaign data/plans/default.toml\n"
      "  srun chanfrac-mpi-campaign data/plans/default.toml --jobs 2    (tools/slurm/campaign.sbatch)\n"
      "  chanfrac campaign status data/plans/default.toml");
}

void setup_campaign(CLI::App& app, const CampaignBackend& backend) {
  auto* cmd = app.add_subcommand("campaign",
                                 "Generate the DEM response table from a plan (resumable; threads or MPI)");
  cmd->require_subcommand(1);
  cmd->footer(
      "Examples:\n"
      "  chanfrac campaign list data/plans/ci.toml\n"
      "  chanfrac campaign run data/plans/ci.toml --jobs 2\n"
      "  chanfrac campaign status data/plans/default.toml");
  auto opt = std::make_shared<CampaignOptions>();

  auto* run = cmd->add_subcommand("run", "Run the plan's unfinished points, then assemble the table");
  add_run_options(run, opt, backend);
  run->footer(run_examples);

  auto* status = cmd->add_subcommand("status", "Show done/running/failed/left points of a plan");
  add_plan_options(status, opt);
  status->footer(
      "Examples:\n  chanfrac campaign status data/plans/default.toml\n"
      "  chanfrac campaign status data/plans/ci.toml --store /scratch/ci-store");
  status->callback([opt] { run_status(*opt); });

  auto* assemble = cmd->add_subcommand("assemble", "Re-assemble the table from the store");
  add_plan_options(assemble, opt);
  assemble->add_option(
      "--out", opt->out,
      "Table file (overrides the plan's `output`; a trimmed plan's full grid goes to T-grid.h5 beside it)");
  assemble->footer("Example:\n  chanfrac campaign assemble data/plans/ci.toml --out /tmp/ci.h5");
  assemble->callback([opt] { run_assemble(*opt); });

  auto* list = cmd->add_subcommand("list", "List the plan's point keys (dry run)");
  add_plan_options(list, opt);
  list->footer("Example:\n  chanfrac campaign list data/plans/ci.toml | wc -l");
  list->callback([opt] { run_list(*opt); });
}

}  // namespace chanfrac::cli
