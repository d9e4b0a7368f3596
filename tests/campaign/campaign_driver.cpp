// Test driver: `campaign_driver PLAN [--jobs N] [--sleep-ms M] [--log FILE] [--fail KEY] [--store DIR]
// [--out FILE]` runs the campaign library's run_campaign with the fake runner (fake_runner.hpp), locally or
// across MPI ranks exactly like `chanfrac campaign run`. Prints one line per finished point and a summary.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <system_error>

#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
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
    const campaign::RunSummary s = campaign::run_campaign(plan, testing::fake_runner(fake), ro);
    if (s.root) {
      std::printf("summary: total %zu already %zu computed %zu failed %zu ranks %d valid %zu/%zu\n", s.total,
                  s.already_done, s.computed, s.failed, s.ranks, s.assembly.valid_nodes, s.assembly.nodes);
    }
    return 0;
  } catch (const std::system_error& e) {
    std::fprintf(stderr, "campaign_driver: %s\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "campaign_driver: %s\n", e.what());
    return 3;
  }
}
