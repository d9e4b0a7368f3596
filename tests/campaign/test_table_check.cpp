// Issue 19 item 2: a consistent table with wrong content. Swapped mesh labels made 30/50 wells use 40/70
// data; axes were never compared with the plan in the provenance. check_table_content catches both.
#include <doctest/doctest.h>

#include <string>

#include "campaign/assemble.hpp"
#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
#include "campaign/table_check.hpp"
#include "campaign_test_util.hpp"
#include "fake_runner.hpp"
#include "surrogate/table_io.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;
namespace fs = std::filesystem;

namespace {

/// The small plan's table, assembled from fake points.
surrogate::Table small_table(const std::string& name) {
  const auto dir = testing::scratch(name);
  const Plan plan = parse_plan(testing::small_plan(dir), (dir / "small.toml").string());
  RunOptions o;
  run_local(plan, testing::fake_runner({}), o);
  return surrogate::read_table(plan.output);
}

void check_refused(const surrogate::Table& t, std::initializer_list<const char*> parts) {
  try {
    check_table_content(t, "t.h5");
    FAIL("check_table_content accepted the table");
  } catch (const surrogate::TableError& e) {
    const std::string msg = e.what();
    INFO(msg);
    for (const char* p : parts) CHECK(msg.find(p) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("an assembled table passes; the shipped tables pass") {
  CHECK_NOTHROW(check_table_content(small_table("check-ok"), "t.h5"));
  for (const char* name : {"default.h5", "default-grid.h5"}) {
    const fs::path f = fs::path(CHANFRAC_SOURCE_DIR) / "data/tables" / name;
    CAPTURE(f);
    CHECK_NOTHROW(read_checked_table(f));
  }
}

TEST_CASE("swapped mesh labels are refused (catalogue and plan)") {
  surrogate::Table t = small_table("check-swap");
  REQUIRE(t.axes.mesh.size() == 2);
  std::swap(t.axes.mesh[0].label, t.axes.mesh[1].label);
  check_refused(t, {"/axes/mesh_label", "row 1", "'40/70'", "swapped"});
  // Without a plan in the provenance the catalogue alone catches it.
  t.provenance.plan_text = "hand-made";
  check_refused(t, {"/axes/mesh_label", "'40/70'"});
}

TEST_CASE("rows using different grain-size readings are refused") {
  surrogate::Table t = small_table("check-mixed");
  t.provenance.plan_text = "hand-made";
  t.axes.mesh[1].d_min_m *= 0.5;  // 20/40 as sieve diameters, 40/70 as paper radii
  t.axes.mesh[1].d_max_m *= 0.5;
  t.axes.mesh[1].d_ave_m *= 0.5;
  check_refused(t, {"/axes/mesh_label", "sieve-diameter", "paper-radius"});
}

TEST_CASE("axes that are not the provenance plan's are refused") {
  const surrogate::Table good = small_table("check-plan");
  SUBCASE("stress") {
    surrogate::Table t = good;
    t.axes.stress_Pa[2] = 31e6;  // plan: 10, 20, 30, 40, 50 MPa
    check_refused(t, {"/axes/stress", "31000000", "provenance plan"});
  }
  SUBCASE("modulus") {
    surrogate::Table t = good;
    t.axes.modulus_Pa[0] = 2.4e12;  // a flipped exponent bit
    check_refused(t, {"/axes/modulus", "provenance plan"});
  }
  SUBCASE("tau far from every nominal value") {
    surrogate::Table t = good;
    t.axes.tau[1] = 0.95;  // nominal 0.3, 0.75, 1.2
    check_refused(t, {"/axes/tau", "0.95"});
  }
  SUBCASE("a mesh the plan does not have") {
    surrogate::Table t = good;
    t.axes.mesh[0].label = "16/30";  // not in the catalogue either
    check_refused(t, {"/axes/mesh_label", "16/30", "provenance plan"});
  }
}
