// Test driver: `campaign_driver PLAN [--jobs N] [--sleep-ms M] [--log FILE] [--fail KEY] [--store DIR]
// [--out FILE]` runs the campaign with the fake runner (fake_runner.hpp): locally (campaign::run_local), or
// across MPI ranks (mpi::run_campaign_mpi, as chanfrac-mpi-campaign does) when launched as several ranks.
// Prints one line per finished point and a summary.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
#ifdef CHANFRAC_HAVE_MPI
#include "campaign/mpi_runner.hpp"
#endif
#include "fake_runner.hpp"

int main(int argc, char** argv) {
  using namespace chanfrac;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: campaign_driver PLAN [--jobs N] [--sleep-ms M] [--log F] [--fail KEY] "
                 "[--store DIR] [--out FILE]\n");
    return 2;
  }
  try {
    campaign::Plan plan = campaign::load_plan(argv[1]);
    testing::FakeOptions fake;
    campaign::RunOptions ro;
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string flag = argv[i], value = argv[i + 1];
      if (flag == "--jobs")
        ro.jobs = static_cast<unsigned>(std::stoul(value));
      else if (flag == "--sleep-ms")
        fake.sleep_ms = std::stoi(value);
      else if (flag == "--log")
        fake.log_file = value;
      else if (flag == "--fail")
        fake.fail_key = value;
      else if (flag == "--store")
        plan.store = value;
      else if (flag == "--out")
        plan.output = value;
      else
        throw std::invalid_argument("unknown flag " + flag);
    }
    ro.on_event = [](const campaign::RunEvent& e) {
      if (e.kind == campaign::RunEvent::Kind::aborting)
        std::fprintf(stderr, "aborting: %s\n", e.message.c_str());
      if (e.kind == campaign::RunEvent::Kind::finished || e.kind == campaign::RunEvent::Kind::failed) {
        std::printf("rank %d/%d: %zu/%zu %s\n", e.rank, e.ranks, e.done, e.todo, e.key.c_str());
      }
    };
    const auto runner = testing::fake_runner(fake);
#ifdef CHANFRAC_HAVE_MPI
    const campaign::RunSummary s = campaign::launch_world_size() > 1
                                       ? campaign::mpi::run_campaign_mpi(plan, runner, ro)
                                       : campaign::run_local(plan, runner, ro);
#else
    if (campaign::launch_world_size() > 1) throw std::runtime_error("built without MPI");
    const campaign::RunSummary s = campaign::run_local(plan, runner, ro);
#endif
    if (s.root) {
      std::printf("summary: total %zu already %zu computed %zu failed %zu ranks %d valid %zu/%zu\n", s.total,
                  s.already_done, s.computed, s.failed, s.ranks, s.assembly.valid_nodes, s.assembly.nodes);
    }
    return 0;
  } catch (const std::exception& e) {  // environment (std::system_error) or internal: 3, as in the CLI
    std::fprintf(stderr, "campaign_driver: %s\n", e.what());
    return 3;
  }
}
