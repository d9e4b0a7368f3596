// `chanfrac campaign ...` as a user runs it: list, status (with failed points), run on a finished store,
// assemble, and a bad plan's exit code and message. Points are computed by campaign_driver (fake runner),
// so the test never depends on the DEM.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "campaign/campaign_test_util.hpp"

namespace fs = std::filesystem;
using chanfrac::testing::read_file;
using chanfrac::testing::run_child;

namespace {

const std::string exe = CHANFRAC_EXE;
const std::string driver = CAMPAIGN_DRIVER;
const std::string ci_plan = std::string(CHANFRAC_SOURCE_DIR) + "/data/plans/ci.toml";

struct Out {
  int code;
  std::string text;
};

Out cli(const fs::path& dir, const std::vector<std::string>& rest) {
  std::vector<std::string> args;
  args.reserve(rest.size() + 1);
  args.push_back(exe);
  for (const auto& a : rest) args.push_back(a);
  const fs::path log = dir / "cli.txt";
  fs::remove(log);
  const int rc = run_child(args, log);
  return {rc, read_file(log)};
}

}  // namespace

TEST_CASE("campaign list and status of the CI plan on an empty store") {
  const auto dir = chanfrac::testing::scratch("cli-empty");
  const Out list = cli(dir, {"campaign", "list", ci_plan});
  CHECK(list.code == 0);
  CHECK(list.text.find("m20-40_c8_E32_t0.5_s1\n") != std::string::npos);
  CHECK(list.text.find("m20-40_c8_E32_t1_s1\n") != std::string::npos);
  CHECK(list.text.find("2 points, 3 stages each") != std::string::npos);
  // With [conventional], the count names both kinds and their sum (it named the channel-cell ones only).
  std::string conv_text = read_file(ci_plan) + "\n[conventional]\ntau = [1.0]\n";
  conv_text.insert(conv_text.find("\n[meshes."),
                   "\nmaterials = \"" + std::string(CHANFRAC_SOURCE_DIR) +
                       "/data/materials/paper.mat\"\n");  // the copy is elsewhere
  chanfrac::testing::write_file(dir / "conv.toml", conv_text);
  const Out conv = cli(dir, {"campaign", "list", (dir / "conv.toml").string()});
  CHECK(conv.code == 0);
  CHECK(conv.text.find("um20-40_c8_E32_t1_s1\n") != std::string::npos);
  CHECK(conv.text.find("3 points (2 channel-cell, 1 conventional), 3 stages each") != std::string::npos);
  // A store that does not exist (a typo, or no run yet) is bad input, not "done 0, left 2".
  const Out typo = cli(dir, {"campaign", "status", ci_plan, "--store", (dir / "store").string()});
  CHECK(typo.code == 2);
  CHECK(typo.text.find("--store '" + (dir / "store").string() + "' does not exist") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "store"));  // status only reads
  const Out none = cli(dir, {"campaign", "assemble", ci_plan, "--store", (dir / "store").string(), "--out",
                             (dir / "t.h5").string()});
  CHECK(none.code == 2);
  CHECK_FALSE(fs::exists(dir / "t.h5"));

  fs::create_directories(dir / "store");  // an empty store
  const Out st = cli(dir, {"campaign", "status", ci_plan, "--store", (dir / "store").string()});
  CHECK(st.code == 0);
  CHECK(st.text.find("points 2: done 0, running 0, failed 0, left 2") != std::string::npos);
  CHECK(st.text.find("time left") == std::string::npos);  // nothing timed: no estimate, not "0s"

  const Out as = cli(dir, {"campaign", "assemble", ci_plan, "--store", (dir / "store").string(), "--out",
                           (dir / "t.h5").string()});
  CHECK(as.code == 1);  // a table with problems: every node invalid
  CHECK(as.text.find("0/6 nodes valid") != std::string::npos);
  CHECK(fs::exists(dir / "t.h5"));
}

TEST_CASE("--out moves a trimmed plan's full grid beside the table, never onto the plan's grid file") {
  const auto dir = chanfrac::testing::scratch("cli-out-grid");
  std::ifstream in(ci_plan);
  std::stringstream text;
  text << in.rdbuf();
  std::string plan = text.str();
  const std::string anchor = "\n[meshes.";
  REQUIRE(plan.find(anchor) != std::string::npos);
  plan.insert(plan.find(anchor),
              "\ntrim_table = true\noutput_grid = \"" + (dir / "plan-grid.h5").string() + "\"\n");
  const fs::path plan_file = dir / "trimmed.toml";
  std::ofstream(plan_file) << plan;
  fs::create_directories(dir / "store");  // empty
  const Out as = cli(dir, {"campaign", "assemble", plan_file.string(), "--store", (dir / "store").string(),
                           "--out", (dir / "t.h5").string()});
  CHECK(as.code == 1);  // every node invalid: no trimmed table, but the grid with its mask
  CHECK(fs::exists(dir / "t-grid.h5"));
  CHECK_FALSE(fs::exists(dir / "plan-grid.h5"));
}

TEST_CASE("campaign status lists failed points; run on a finished store only assembles") {
  const auto dir = chanfrac::testing::scratch("cli-failed");
  const std::string store = (dir / "store").string(), out = (dir / "t.h5").string();
  REQUIRE(run_child({driver, ci_plan, "--store", store, "--out", out, "--fail", "m20-40_c8_E32_t1_s1"},
                    dir / "driver.txt") == 0);
  const Out st = cli(dir, {"campaign", "status", ci_plan, "--store", store});
  CHECK(st.code == 0);
  CHECK(st.text.find("done 1, running 0, failed 1, left 0") != std::string::npos);
  CHECK(st.text.find("failed: m20-40_c8_E32_t1_s1: fake failure for m20-40_c8_E32_t1_s1") !=
        std::string::npos);

  // Nothing left to compute: `run` must not call the DEM runner, only re-assemble; exit 1 for the failure.
  const Out run = cli(dir, {"campaign", "run", ci_plan, "--store", store, "--out", out, "--jobs", "2"});
  CAPTURE(run.text);
  CHECK(run.code == 1);
  CHECK(run.text.find("2 already in") != std::string::npos);
  CHECK(run.text.find("0 computed") != std::string::npos);
  CHECK(run.text.find("3/6 nodes valid") != std::string::npos);
  CHECK(run.text.find("failed: m20-40_c8_E32_t1_s1") != std::string::npos);
}

TEST_CASE("campaign status estimates the time left from the stored timings") {
  const auto dir = chanfrac::testing::scratch("cli-time-left");
  const std::string store = (dir / "store").string(), out = (dir / "t.h5").string();
  REQUIRE(run_child({driver, ci_plan, "--store", store, "--out", out}, dir / "driver.txt") == 0);
  fs::remove(fs::path(store) / "m20-40_c8_E32_t1_s1.point");  // one point left, one timed
  const Out st = cli(dir, {"campaign", "status", ci_plan, "--store", store});
  CAPTURE(st.text);
  CHECK(st.code == 0);
  CHECK(st.text.find("done 1, running 0, failed 0, left 1") != std::string::npos);
  CHECK(st.text.find("time left, estimated from the timings of 1 stored point(s)") != std::string::npos);
  CHECK(st.text.find("100.0 % of it: 1 point(s) 20/40 tau 1") != std::string::npos);
  // Where the estimate comes from: the mesh's own point, with its particle count (cost.hpp).
  CHECK(st.text.find("from their own stored points: 20/40 (~") != std::string::npos);
  CHECK(st.text.find("particles a point, 1 point(s) left") != std::string::npos);
  CHECK(st.text.find("extrapolated") == std::string::npos);
}

TEST_CASE("campaign assemble names the points with a stage outside the conductivity model") {
  const auto dir = chanfrac::testing::scratch("cli-outside");
  std::string text = read_file(ci_plan);
  REQUIRE(text.find("tau = [0.5, 1.0]") != std::string::npos);
  text.replace(text.find("tau = [0.5, 1.0]"), 16, "tau = [0.3, 1.0]");
  text += "fake_solid_above_MPa = 20\n";  // the fake's seed 1 at tau 0.3 records porosity 0 from 30 MPa
  chanfrac::testing::write_file(dir / "solid.toml", text);
  const std::string store = (dir / "store").string(), out = (dir / "t.h5").string();
  REQUIRE(run_child({driver, (dir / "solid.toml").string(), "--store", store, "--out", out},
                    dir / "driver.txt") == 0);
  const Out as =
      cli(dir, {"campaign", "assemble", (dir / "solid.toml").string(), "--store", store, "--out", out});
  CAPTURE(as.text);
  CHECK(as.code == 0);  // every point finished: nodes invalid for a stated reason are not an error
  CHECK(as.text.find("4/6 nodes valid") != std::string::npos);
  CHECK(as.text.find("outside the conductivity model") != std::string::npos);
  CHECK(as.text.find("in 1 point(s), e.g. m20-40_c8_E32_t0.3_s1") != std::string::npos);
  CHECK(as.text.find("20/40 c 8 kg/m^2 tau 0.3: 1 point(s), first at 30 MPa, porosity 0, w_f ") !=
        std::string::npos);
}

TEST_CASE("a bad plan exits with code 2 and a message naming file, key, value and range") {
  const auto dir = chanfrac::testing::scratch("cli-bad");
  std::string text = read_file(ci_plan);
  text.replace(text.find("tau = [0.5, 1.0]"), 16, "tau = [0.5, 5.0]");
  chanfrac::testing::write_file(dir / "bad.toml", text);
  const Out r = cli(dir, {"campaign", "status", (dir / "bad.toml").string()});
  CHECK(r.code == 2);
  CHECK(r.text.find("bad.toml:") != std::string::npos);
  CHECK(r.text.find("axes.tau[1] = 5 is outside the allowed range (0, 3.65979)") != std::string::npos);
}
