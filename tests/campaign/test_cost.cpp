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

PointSpec spec(const std::string& mesh, double tau, std::uint64_t seed = 1) {
  PointSpec p;
  p.mesh = mesh;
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

TEST_CASE("an untimed cell is predicted from its mesh and τ terms: exact for a product cost") {
  // t = A_mesh * B_tau: the fit recovers the two missing cells exactly (log-additive model).
  const std::map<std::string, double> A{{"40/70", 3.0}, {"30/50", 1.5}, {"20/40", 1.0}};
  const std::map<double, double> B{{0.03, 20.0}, {0.1, 6.0}, {0.5, 1.0}, {1.0, 0.8}};
  CostModel m;
  for (const auto& [mesh, a] : A) {
    for (const auto& [tau, b] : B) {
      if (mesh == "40/70" && tau < 0.3) continue;  // the costly cells not yet computed
      m.add(spec(mesh, tau), 11.0 * a * b);
    }
  }
  CHECK(m.predict(spec("40/70", 0.03)) == doctest::Approx(11.0 * 3.0 * 20.0).epsilon(1e-9));
  CHECK(m.predict(spec("40/70", 0.1)) == doctest::Approx(11.0 * 3.0 * 6.0).epsilon(1e-9));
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
  CHECK(estimate_seconds_left(m, left, {5, 0, 0}, 1) == doctest::Approx(55));  // a has run 5 s
  CHECK(estimate_seconds_left(m, left, {50, 0, 0}, 1) == doctest::Approx(50));  // overdue: ~done, not < 0
  CHECK(estimate_seconds_left(m, {}, {}, 1) == 0);
  CHECK(estimate_seconds_left(CostModel{}, left, {}, 1) < 0);
}

TEST_CASE("run_pool reports the ETA from the stored timings, then from its own points") {
  const auto dir = testing::scratch("cost_eta");
  const Plan plan = parse_plan(testing::small_plan(dir), (dir / "small.toml").string());
  const std::vector<PointSpec> points = expand(plan);
  REQUIRE(points.size() == 24);
  CostModel stored;
  for (const PointSpec& p : points) stored.add(p, 100.0);  // as if a slower machine had timed them all
  std::vector<RunEvent> events;
  const Store store(plan.store);
  const PoolCounts c = run_pool(points, testing::fake_runner({}), store, plan.name, 2, 0, 1,
                                [&events](const RunEvent& e) { events.push_back(e); }, stored);
  CHECK(c.finished == 24);
  REQUIRE_FALSE(events.empty());
  // First event: one point started a moment ago, 24 points of 100 s left on 2 workers.
  CHECK(events.front().kind == RunEvent::Kind::started);
  CHECK(events.front().eta_s == doctest::Approx(1200).epsilon(1e-3));
  // The finished points' own timings (1 ms each) join their cells' medians: the ETA falls to 0.
  CHECK(events.back().kind == RunEvent::Kind::finished);
  CHECK(events.back().eta_s == 0);
  double last_eta = 1e300;
  bool never_rises = true;
  for (const RunEvent& e : events) {
    if (e.kind != RunEvent::Kind::finished) continue;
    never_rises = never_rises && e.eta_s <= last_eta + 1e-9;
    last_eta = e.eta_s;
  }
  CHECK(never_rises);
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
  CHECK(st.seconds_left_one_worker > 0);
  CHECK(st.seconds_left_one_worker < 12 * 1.0);  // the fake's points take ~1 ms each
  CHECK(st.longest_left > 0);
  std::size_t grouped = 0;
  double summed = 0;
  for (const auto& g : st.left_groups) {
    grouped += g.points;
    summed += g.seconds;
  }
  CHECK(grouped == 12);
  CHECK(summed == doctest::Approx(st.seconds_left_one_worker));
}
