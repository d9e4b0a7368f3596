// Cost model of campaign points (campaign/cost.hpp): cell medians, the log-additive fit for cells not
// yet timed, the time-left estimate, and the ETA that run_pool reports from it.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "campaign/cost.hpp"
#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
#include "campaign_test_util.hpp"
#include "fake_runner.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;

namespace {

PointSpec spec(const std::string& mesh, double tau, std::uint64_t seed = 1, double c = 8) {
  PointSpec p;
  p.mesh = mesh;
  p.concentration_kg_m2 = c;
  p.tau = tau;
  p.seed = seed;
  return p;
}

}  // namespace

TEST_CASE("a timed (mesh, τ) cell predicts the median of its timings; bad timings are ignored") {
  CostModel m;
  CHECK(m.predict(spec("20/40", 0.5)) < 0);  // nothing timed: unknown
  m.add(spec("20/40", 0.5), 10);
  m.add(spec("20/40", 0.5, 2), 30);
  m.add(spec("20/40", 0.5, 3), 20);
  m.add(spec("20/40", 0.5, 4), 0.0);
  m.add(spec("20/40", 0.5, 5), -3.0);
  m.add(spec("20/40", 0.5, 6), std::nan(""));
  CHECK(m.samples() == 3);
  CHECK(m.predict(spec("20/40", 0.5)) == doctest::Approx(20.0).epsilon(1e-12));
  m.add(spec("20/40", 0.5, 7), 26);
  CHECK(m.predict(spec("20/40", 0.5)) == doctest::Approx(23.0).epsilon(1e-12));  // even count: mid-pair
}

TEST_CASE("an untimed cell is predicted from its mesh, concentration and τ terms: exact for a product cost") {
  // t = A_mesh * C_c * B_tau: the fit recovers the missing cells exactly (log-additive model).
  const std::map<std::string, double> A{{"40/70", 3.0}, {"30/50", 1.5}, {"20/40", 1.0}};
  const std::map<double, double> C{{6.0, 0.8}, {8.0, 1.0}, {10.0, 1.9}};
  const std::map<double, double> B{{0.03, 20.0}, {0.1, 6.0}, {0.5, 1.0}, {1.0, 0.8}};
  CostModel m;
  for (const auto& [mesh, a] : A)
    for (const auto& [c, g] : C)
      for (const auto& [tau, b] : B) {
        if (mesh == "40/70" && tau < 0.3) continue;  // the costly cells not yet computed
        if (mesh == "20/40" && c == 10.0) continue;  // nor 20/40 at 10 kg/m2
        m.add(spec(mesh, tau, 1, c), 11.0 * a * g * b);
      }
  CHECK(m.predict(spec("40/70", 0.03, 1, 10)) == doctest::Approx(11.0 * 3.0 * 1.9 * 20.0).epsilon(1e-9));
  CHECK(m.predict(spec("40/70", 0.1, 1, 6)) == doctest::Approx(11.0 * 3.0 * 0.8 * 6.0).epsilon(1e-9));
  CHECK(m.predict(spec("20/40", 0.5, 1, 10)) == doctest::Approx(11.0 * 1.0 * 1.9 * 1.0).epsilon(1e-9));
  // A τ never timed takes the mean τ term (geometric mean of B), a mesh never timed the mean mesh term.
  const double gB = std::pow(20.0 * 6.0 * 1.0 * 0.8, 0.25);
  const double gA = std::pow(3.0 * 1.5 * 1.0, 1.0 / 3.0);
  CHECK(m.predict(spec("20/40", 2.0)) == doctest::Approx(11.0 * 1.0 * gB).epsilon(1e-9));
  CHECK(m.predict(spec("16/30", 0.5)) == doctest::Approx(11.0 * gA * 1.0).epsilon(1e-9));
}

TEST_CASE("time left: predicted costs over the workers, never below the longest point") {
  CostModel m;
  m.add(spec("20/40", 0.5), 10);
  m.add(spec("40/70", 0.03), 40);
  const PointSpec a = spec("20/40", 0.5), b = spec("20/40", 0.5, 2), c = spec("40/70", 0.03);
  const std::vector<const PointSpec*> left{&a, &b, &c};
  CHECK(estimate_seconds_left(m, left, {}, 1) == doctest::Approx(60));
  CHECK(estimate_seconds_left(m, left, {}, 2) == doctest::Approx(40));  // 60 / 2 < the 40 s point
  CHECK(estimate_seconds_left(m, left, {}, 8) == doctest::Approx(40));
  CHECK(estimate_seconds_left(m, left, {5, 0, 0}, 1) == doctest::Approx(55));   // a has run 5 s
  CHECK(estimate_seconds_left(m, left, {50, 0, 0}, 1) == doctest::Approx(50));  // overdue: ~done, not < 0
  CHECK(estimate_seconds_left(m, left, {0, 0, 30}, 2) == doctest::Approx(15));  // 30 / 2 > the 10 s left
  CHECK(estimate_seconds_left(m, {}, {}, 1) == 0);
  CHECK(estimate_seconds_left(CostModel{}, left, {}, 1) < 0);
}

TEST_CASE("run_pool reports the ETA from the stored timings, then from its own points") {
  const auto dir = testing::scratch("cost_eta");
  const Plan plan = parse_plan(testing::small_plan(dir), (dir / "small.toml").string());
  const std::vector<PointSpec> points = expand(plan);
  REQUIRE(points.size() == 24);
  REQUIRE(points[1].mesh == points[0].mesh);  // the expansion's last axis is the seed: same cell
  REQUIRE(points[1].tau == points[0].tau);
  REQUIRE(points[1].concentration_kg_m2 == points[0].concentration_kg_m2);
  CostModel stored;
  stored.add(points[0], 100.0);  // one timing, as if a slower machine had computed that point
  std::vector<RunEvent> finished;
  double first_eta = -2;
  const Store store(plan.store);
  const PoolCounts c = run_pool(
      points, testing::fake_runner({}), store, plan.name, 1, 0, 1,
      [&](const RunEvent& e) {
        if (first_eta == -2) first_eta = e.eta_s;
        if (e.kind == RunEvent::Kind::finished) finished.push_back(e);
      },
      stored);
  CHECK(c.finished == 24);
  REQUIRE(finished.size() == 24);
  // Before anything ran: every point is predicted at the one timing (100 s), one worker.
  CHECK(first_eta == doctest::Approx(2400).epsilon(1e-3));
  // After the first point (fake: 1 ms), its cell's median is (100 + 0.001) / 2 and the model predicts
  // the whole table at that; a mean over this run's points would say 23 x 1 ms.
  CHECK(finished[0].eta_s == doctest::Approx(23 * 50.0005).epsilon(1e-3));
  // After the second (same cell): the median of {100, 0.001, 0.001} is 1 ms for every point.
  CHECK(finished[1].eta_s == doctest::Approx(22 * 0.001).epsilon(1e-3));
  CHECK(finished.back().eta_s == 0);
}

TEST_CASE("campaign status estimates the time left from the store's timings") {
  const auto dir = testing::scratch("cost_status");
  const Plan plan = parse_plan(testing::small_plan(dir), (dir / "small.toml").string());
  CampaignStatus st = campaign_status(plan);
  CHECK(st.timed == 0);
  CHECK(st.seconds_left_one_worker < 0);  // nothing timed: unknown, not 0
  // Compute half of the points (the first 12 of the expansion), then ask again.
  std::vector<PointSpec> half = expand(plan);
  half.resize(12);
  run_pool(half, testing::fake_runner({}), Store(plan.store), plan.name, 1, 0, 1, {});
  st = campaign_status(plan);
  CHECK(st.done == 12);
  CHECK(st.left == 12);
  CHECK(st.timed == 12);
  CHECK(st.seconds_left_one_worker == doctest::Approx(12 * 0.001));  // the fake's points take 1 ms each
  CHECK(st.longest_left > 0);
  std::size_t grouped = 0;
  double summed = 0;
  for (const auto& g : st.left_groups) {
    grouped += g.points;
    summed += g.seconds;
  }
  CHECK(grouped == 12);
  CHECK(summed == doctest::Approx(st.seconds_left_one_worker));
  // Per worker count: the sum spread over the workers, never below the longest point (makespan_seconds).
  CHECK(st.seconds_left(1) == doctest::Approx(12 * 0.001));
  CHECK(st.seconds_left(2) == doctest::Approx(6 * 0.001));
  CHECK(st.seconds_left(100) == doctest::Approx(st.longest_left));
  CHECK(CampaignStatus{}.seconds_left(2) < 0);  // unknown stays unknown
}

TEST_CASE("makespan_seconds: the work over the workers, never below the longest point") {
  CHECK(makespan_seconds(100, 10, 1) == 100);
  CHECK(makespan_seconds(100, 10, 4) == 25);
  CHECK(makespan_seconds(100, 40, 4) == 40);
  CHECK(makespan_seconds(100, 10, 0) == 100);  // 0 workers read as 1
  CHECK(makespan_seconds(-1, 0, 2) == -1);
}
