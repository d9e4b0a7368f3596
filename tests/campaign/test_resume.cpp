// The campaign as a process: SIGKILL mid-run and resume (no finished point recomputed, same table as an
// uninterrupted run), and an MPI run over 2 ranks giving the 1-rank table.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "campaign/assemble.hpp"
#include "campaign/plan.hpp"
#include "campaign_test_util.hpp"
#include "surrogate/table_io.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;
namespace fs = std::filesystem;

namespace {

const std::string driver = CAMPAIGN_DRIVER;

surrogate::Table table_of(const fs::path& plan_file) {
  const Plan p = load_plan(plan_file);
  surrogate::Table t = surrogate::read_table(p.output);
  t.provenance.plan_text.clear();  // holds the scratch directory names
  return t;
}

}  // namespace

TEST_CASE("a campaign killed mid-run resumes without recomputing finished points and gives the same table") {
  const fs::path ref_plan = testing::small_plan_file("resume-reference");
  REQUIRE(testing::run_child({driver, ref_plan.string(), "--jobs", "2"},
                             ref_plan.parent_path() / "out.txt") == 0);

  const fs::path plan = testing::small_plan_file("resume");
  const fs::path dir = plan.parent_path();
  const Plan p = load_plan(plan);
  const pid_t pid = testing::spawn(
      {driver, plan.string(), "--jobs", "2", "--sleep-ms", "40", "--log", (dir / "log1").string()},
      dir / "out1.txt");
  // Kill once a few points are stored, well before the 24 points (~0.5 s) are through.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (testing::stored_keys(p.store).size() < 4 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGKILL);
  REQUIRE(testing::wait_child(pid) == 128 + SIGKILL);
  const auto finished = testing::stored_keys(p.store);
  INFO("finished before the kill: ", finished.size());
  REQUIRE(finished.size() >= 4);
  REQUIRE(finished.size() < 24);  // really interrupted
  CHECK_FALSE(fs::exists(p.output));

  REQUIRE(testing::run_child({driver, plan.string(), "--jobs", "2", "--log", (dir / "log2").string()},
                             dir / "out2.txt") == 0);
  const auto recomputed = testing::logged_keys(dir / "log2");
  const std::set<std::string> done_before(finished.begin(), finished.end());
  for (const auto& k : recomputed)
    CHECK_MESSAGE(done_before.count(k) == 0, "recomputed finished point " << k);
  CHECK(recomputed.size() == 24 - finished.size());
  CHECK(std::set<std::string>(recomputed.begin(), recomputed.end()).size() == recomputed.size());
  CHECK(testing::stored_keys(p.store).size() == 24);
  // No marker or temporary is left behind (.lock is the store's lock file, store_lock.hpp).
  for (const auto& e : fs::directory_iterator(p.store))
    CHECK((e.path().extension() == ".point" || e.path().filename() == ".lock"));

  CHECK(testing::table_difference(table_of(plan), table_of(ref_plan)).empty());
}

TEST_CASE("two MPI ranks produce the one-rank table") {
  if (const std::string why = testing::mpi_skip_reason(); !why.empty()) {
    MESSAGE(why << ": skipped");
    return;
  }
  const std::string mpirun = testing::mpirun_path();
  const fs::path ref_plan = testing::small_plan_file("mpi-reference");
  REQUIRE(testing::run_child({driver, ref_plan.string(), "--jobs", "1"},
                             ref_plan.parent_path() / "out.txt") == 0);

  const fs::path plan = testing::small_plan_file("mpi");
  const fs::path dir = plan.parent_path();
  const auto& env = testing::mpirun_env();
  const int rc = testing::run_child(
      {mpirun, "-np", "2", "--oversubscribe", driver, plan.string(), "--log", (dir / "log").string()},
      dir / "out.txt", env);
  INFO(testing::read_file(dir / "out.txt"));
  REQUIRE(rc == 0);
  // Both ranks computed points, together each point exactly once.
  std::set<std::string> ranks, keys;
  std::size_t n = 0;
  for (const auto& l : testing::lines(dir / "log")) {
    keys.insert(l.substr(0, l.find(' ')));
    ranks.insert(l.substr(l.find(' ') + 1));
    ++n;
  }
  CHECK(ranks == std::set<std::string>{"0", "1"});
  CHECK(n == 24);
  CHECK(keys.size() == 24);
  CHECK(testing::read_file(dir / "out.txt").find("ranks 2") != std::string::npos);
  CHECK(testing::table_difference(table_of(plan), table_of(ref_plan)).empty());
}
