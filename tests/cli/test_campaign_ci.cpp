// data/plans/ci.toml end to end on the real channel-cell DEM, as a user runs it:
//   `chanfrac campaign run` (2 threads) → table → `chanfrac design` on a wells file;
//   the same plan under `mpirun -np 2` gives the identical table;
//   a run SIGKILLed after its first point was stored resumes without recomputing that point (its file
//   is byte-identical afterwards, finish time included) and ends with the uninterrupted run's table.
// Two coarse points (20/40, tau 0.5 and 1.0, 3 stages): each run costs about 10 s of CPU.
#include <doctest/doctest.h>

#include <chrono>
#include <string>
#include <thread>

#include "campaign/campaign_test_util.hpp"
#include "surrogate/table_io.hpp"

namespace fs = std::filesystem;
using namespace chanfrac;
using testing::read_file;
using testing::run_child;

namespace {

const std::string exe = CHANFRAC_EXE;
const std::string mpirun = testing::mpirun_path();
const std::string ci_plan = std::string(CHANFRAC_SOURCE_DIR) + "/data/plans/ci.toml";

struct Run {
  int code;
  std::string text;
};

Run campaign_run(const fs::path& dir, const std::string& tag, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{exe,       "campaign",
                                "run",     ci_plan,
                                "--store", (dir / ("store-" + tag)).string(),
                                "--out",   (dir / (tag + ".h5")).string()};
  for (const auto& a : extra) args.push_back(a);
  const fs::path log = dir / (tag + ".txt");
  const int rc = run_child(args, log);
  return {rc, read_file(log)};
}

surrogate::Table table(const fs::path& file) { return surrogate::read_table(file); }

}  // namespace

TEST_CASE("ci plan: campaign -> table -> design, 2 MPI ranks = 1 rank, SIGKILL + resume = uninterrupted") {
  const fs::path dir = testing::scratch("ci-e2e");

  // 1. The reference run: two threads.
  const Run ref = campaign_run(dir, "ref", {"--jobs", "2"});
  INFO(ref.text);
  REQUIRE(ref.code == 0);
  CHECK(ref.text.find("2 computed, 0 failed") != std::string::npos);
  CHECK(ref.text.find("6/6 nodes valid") != std::string::npos);
  const surrogate::Table t_ref = table(dir / "ref.h5");
  // The cell is fitted to the nominal tau (fit_rock_to_cell): the tau axis is the plan's.
  REQUIRE(t_ref.axes.tau.size() == 2);
  CHECK(t_ref.axes.tau[0] == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(t_ref.axes.tau[1] == doctest::Approx(1.0).epsilon(1e-12));
  // Physical sanity of what the DEM measured at every node: void fraction in (0, 1), the channel
  // closes under load (w_f < h0 = 6 mm and falls from 10 to 50 MPa), the pillar keeps its bonds counted.
  for (std::size_t it = 0; it < 2; ++it) {
    double last_w = 7e-3;
    for (std::size_t is = 0; is < 3; ++is) {
      const std::size_t n = t_ref.axes.index(0, 0, 0, it, is);
      const double phi = t_ref.at(surrogate::Field::porosity, n);
      const double w = t_ref.at(surrogate::Field::channel_aperture, n);
      CAPTURE(it);
      CAPTURE(is);
      CHECK(phi > 0.0);
      CHECK(phi < 1.0);
      CHECK(w < last_w);
      last_w = w;
      CHECK(t_ref.at(surrogate::Field::initial_bonds, n) > 0.0);
    }
  }

  // 2. `chanfrac design` on a wells file inside the CI table (20/40, 8 kg/m2, E 32 GPa, 30 MPa).
  {
    const std::string wells = std::string(CHANFRAC_SOURCE_DIR) + "/data/wells/shengli-a11.csv";
    std::string text = read_file(wells);
    const std::string header = text.substr(0, text.find("\nA11-X1") + 1);
    testing::write_file(
        dir / "wells.csv",
        header + "CI-1,channel,3000,3050,20,1.4,1.4,30,10,0.1,0.1,2,2,40,,,20/40,32,0.28,8,5,6\n");
    const fs::path log = dir / "design.txt";
    const int rc =
        run_child({exe, "design", (dir / "wells.csv").string(), "--table", (dir / "ref.h5").string()}, log);
    const std::string out = read_file(log);
    INFO(out);
    CHECK(rc == 0);
    CHECK(out.find("1 wells designed, 0 rejected") != std::string::npos);
    CHECK(out.find("CI-1") != std::string::npos);
  }

  // 3. Two MPI ranks: the same table, bit for bit (creation time aside).
  if (const std::string why = testing::mpi_skip_reason(); why.empty()) {
    const fs::path log = dir / "mpi.txt";
    const int rc = run_child({mpirun, "-np", "2", "--oversubscribe", exe, "campaign", "run", ci_plan,
                              "--store", (dir / "store-mpi").string(), "--out", (dir / "mpi.h5").string()},
                             log, testing::mpirun_env());
    const std::string out = read_file(log);
    INFO(out);
    REQUIRE(rc == 0);
    CHECK(out.find("(2 MPI ranks)") != std::string::npos);
    CHECK(testing::table_difference(table(dir / "mpi.h5"), t_ref).empty());
  } else {
    MESSAGE(why << ": the 2-rank comparison was skipped");
  }

  // 4. SIGKILL after the first point is stored (one worker, so the second point is in flight), resume.
  {
    const fs::path store = dir / "store-kill";
    const pid_t pid = testing::spawn({exe, "campaign", "run", ci_plan, "--store", store.string(), "--out",
                                      (dir / "kill.h5").string(), "--jobs", "1"},
                                     dir / "kill1.txt");
    // Wait on the event (the first point file appears, or the run ends), not on a wall-clock budget: a
    // loaded machine may take minutes for the first point; ctest's timeout is the only limit.
    int status = 0;
    bool exited = false;
    while (testing::stored_keys(store).empty()) {
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    REQUIRE_MESSAGE(!exited, read_file(dir / "kill1.txt"));
    ::kill(pid, SIGKILL);
    REQUIRE(testing::wait_child(pid) == 128 + SIGKILL);
    const auto finished = testing::stored_keys(store);
    REQUIRE(finished.size() == 1);  // killed with the second point in flight
    const fs::path first = store / (finished.front() + ".point");
    const std::string before = read_file(first);
    CHECK_FALSE(fs::exists(dir / "kill.h5"));

    const Run resumed = campaign_run(dir, "kill", {"--jobs", "1"});
    INFO(resumed.text);
    REQUIRE(resumed.code == 0);
    CHECK(resumed.text.find("1 already in") != std::string::npos);
    CHECK(resumed.text.find("1 computed, 0 failed") != std::string::npos);
    CHECK(read_file(first) == before);  // not recomputed: same bytes, same finish time
    CHECK(testing::stored_keys(store).size() == 2);
    for (const auto& e : fs::directory_iterator(store))
      CHECK((e.path().extension() == ".point" || e.path().filename() == ".lock"));
    CHECK(testing::table_difference(table(dir / "kill.h5"), t_ref).empty());
  }
}
