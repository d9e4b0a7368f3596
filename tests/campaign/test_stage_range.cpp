// The stage list {start, step, max} (campaign/stage_range.hpp), alone and through both of its readers:
// the plan's axes.stress_MPa and the channel-cell config's loading.stress_MPa.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "campaign/campaign_test_util.hpp"
#include "campaign/cell_config.hpp"
#include "campaign/plan.hpp"
#include "campaign/stage_range.hpp"

using namespace chanfrac::campaign;
namespace testing = chanfrac::testing;

namespace {

std::string refusal_of(double start, double step, double max) {
  try {
    (void)expand_stage_range(start, step, max, "loading.stress_MPa");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("stage list: a dividing step keeps max, a step that does not divide stops below it") {
  const std::vector<double> shipped = expand_stage_range(2.5, 2.5, 60.0, "s");
  REQUIRE(shipped.size() == 24);
  for (std::size_t i = 0; i < shipped.size(); ++i) CHECK(shipped[i] == 2.5 + static_cast<double>(i) * 2.5);
  CHECK(shipped.back() == 60.0);
  CHECK(expand_stage_range(1.0, 2.0, 6.0, "s") == std::vector<double>{1.0, 3.0, 5.0});
  CHECK(expand_stage_range(5.0, 1.0, 5.0, "s") == std::vector<double>{5.0});
}

TEST_CASE("stage list: a last value over max by rounding is max itself") {
  // 0.1 + 2 × 0.1 = 0.30000000000000004 > 0.3, and (0.3 − 0.1)/0.1 = 1.9999999999999998 < 2.
  const std::vector<double> v = expand_stage_range(0.1, 0.1, 0.3, "s");
  REQUIRE(v.size() == 3);
  CHECK(v[0] == 0.1);
  CHECK(v[1] == 0.2);
  CHECK(v[2] == 0.3);
}

TEST_CASE("stage list: non-positive steps, a max below start and too many stages name field and value") {
  CHECK(refusal_of(10, 0, 50) == "loading.stress_MPa.step = 0 must be > 0 (and finite)");
  CHECK(refusal_of(10, -5, 50) == "loading.stress_MPa.step = -5 must be > 0 (and finite)");
  CHECK(refusal_of(50, 5, 10) == "loading.stress_MPa.max = 10 is below start = 50");
  const std::string many = refusal_of(0.0, 1e-9, 50);
  CHECK(many.find("loading.stress_MPa = {start = 0, step = 1e-09, max = 50} gives 50000000001 stages") == 0);
  CHECK(many.find("at most 10000 allowed") != std::string::npos);
  CHECK(expand_stage_range(1, 1, 10000, "s").size() == max_stage_count);  // the limit itself passes
  CHECK(refusal_of(1, 1, 10001).find("gives 10001 stages") != std::string::npos);
}

TEST_CASE("both readers use it and name their file and key") {
  const auto dir = testing::scratch("stage-range");
  // The plan: axes.stress_MPa.
  std::string plan = testing::small_plan(dir);
  const std::string from = "stress_MPa = { start = 10, step = 10, max = 50 }";
  plan.replace(plan.find(from), from.size(), "stress_MPa = { start = 0.1, step = 0.1, max = 0.3 }");
  CHECK(parse_plan(plan, "p.toml").stages_Pa ==
        std::vector<double>{0.1 * 1e6, 0.2 * 1e6, expand_stage_range(0.1, 0.1, 0.3, "s")[2] * 1e6});
  plan.replace(plan.find("step = 0.1"), 10, "step = 1e-9");
  CHECK_THROWS_WITH_AS(
      parse_plan(plan, "p.toml"),
      doctest::Contains("p.toml:17: axes.stress_MPa = {start = 0.1, step = 1e-09, max = 0.3} gives"),
      std::invalid_argument);
  // The channel-cell config: loading.stress_MPa.
  const std::string mat = std::string(CHANFRAC_SOURCE_DIR) + "/data/materials/paper.mat";
  const auto cell = [&](const std::string& stages) {
    const auto file = dir / "cell.toml";
    testing::write_file(file, "materials = \"" + mat + "\"\n[loading]\nstress_MPa = " + stages + "\n");
    return load_cell_config(file);
  };
  const auto s = cell("{ start = 0.1, step = 0.1, max = 0.3 }");
  std::vector<double> want;
  for (double v : expand_stage_range(0.1, 0.1, 0.3, "s")) want.push_back(v * 1e6);
  CHECK(s.stages == want);
  CHECK_THROWS_WITH_AS(cell("{ start = 10, step = 0, max = 50 }"),
                       doctest::Contains("cell.toml:3: loading.stress_MPa.step = 0 must be > 0"),
                       std::invalid_argument);
}
