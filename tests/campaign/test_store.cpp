// Store: exact round trip, torn and foreign files detected, atomic writes leave no temporaries, markers.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "campaign/plan.hpp"
#include "campaign/store.hpp"
#include "campaign_test_util.hpp"
#include "fake_runner.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;

namespace {

PointSpec some_spec() {
  const Plan p = parse_plan(testing::small_plan("/tmp/unused"), "s.toml");
  return expand(p)[7];
}

}  // namespace

TEST_CASE("a stored point reads back bit for bit") {
  PointResult r = testing::fake_result(some_spec());
  r.stages[1].porosity = 0.1 + 0.2;  // not a short decimal
  r.stages[2].converged = false;
  r.stages[3].unbalanced_ratio = std::numeric_limits<double>::denorm_min();
  r.stages[2].rock_tensile_failures = 426;
  r.stages[3].rock_shear_failures = 31;
  StoredPoint p{.status = PointStatus::ok,
                .key = r.spec.key(),
                .spec_hash = spec_hash(r.spec),
                .plan_name = "small",
                .message = {},
                .host = "h",
                .finished_utc = "2026-01-01T00:00:00Z",
                .build = "test",
                .result = r};
  p.build = "5c736857fb39-dirty";
  const StoredPoint q = parse_point(format_point(p));
  CHECK(q.build == p.build);
  CHECK(q.key == p.key);
  CHECK(q.spec_hash == p.spec_hash);
  CHECK(q.result.tau_actual == r.tau_actual);
  CHECK(q.result.initial_bonds == r.initial_bonds);
  REQUIRE(q.result.stages.size() == r.stages.size());
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    CHECK(q.result.stages[i].stress_Pa == r.stages[i].stress_Pa);
    CHECK(q.result.stages[i].porosity == r.stages[i].porosity);
    CHECK(q.result.stages[i].channel_aperture_m == r.stages[i].channel_aperture_m);
    CHECK(q.result.stages[i].unbalanced_ratio == r.stages[i].unbalanced_ratio);
    CHECK(q.result.stages[i].converged == r.stages[i].converged);
    CHECK(q.result.stages[i].rock_tensile_failures == r.stages[i].rock_tensile_failures);
    CHECK(q.result.stages[i].rock_shear_failures == r.stages[i].rock_shear_failures);
    CHECK(q.result.stages[i].steps == r.stages[i].steps);
  }

  StoredPoint f{.status = PointStatus::failed,
                .key = "k",
                .spec_hash = 1,
                .plan_name = "small",
                .message = "line one\nline two \\ end",
                .host = "h",
                .finished_utc = "t",
                .build = "test",
                .result = {}};
  CHECK(parse_point(format_point(f)).message == f.message);
}

TEST_CASE("a format-1 point file (no rock failure counts) still reads, its rock counts unknown") {
  std::string text =
      "chanfrac-point 1\nkey m20-40_c10_E32_t0.3_s1\nspec_hash a5f568ea3f149638\nplan default\nstatus ok\n"
      "host vm\nfinished_utc 2026-12-16T09:30:44Z\nwall_seconds 15.1\ntau_actual 0.3\ninitial_bonds 861\n"
      "stages 1\ncolumns stress_Pa porosity channel_aperture_m pillar_aperture_m pillar_height_m "
      "pillar_radius_m "
      "tensile_failures shear_failures unbalanced_ratio steps converged\n"
      "2500000 0.3 0.0054 0.0055 0.0059 0.0049 2 1 0.00089 2800 1\n";
  text += "end " + fmt::format("{:016x}", fnv1a(text)) + "\n";
  const StoredPoint q = parse_point(text);
  REQUIRE(q.result.stages.size() == 1);
  const StageRecord& r = q.result.stages[0];
  CHECK(r.channel_aperture_m == 0.0054);
  CHECK(r.tensile_failures == 2);
  CHECK(r.shear_failures == 1);
  CHECK(r.unbalanced_ratio == 0.00089);
  CHECK(r.steps == 2800);
  CHECK(r.converged);
  CHECK(std::isnan(r.rock_tensile_failures));
  CHECK(std::isnan(r.rock_shear_failures));
  CHECK(q.build == "unknown");
  // A format-2 header with format-1 rows is torn, not silently misread.
  std::string mixed = text.substr(0, text.find("end "));
  mixed.replace(0, 16, "chanfrac-point 2");
  mixed += "end " + fmt::format("{:016x}", fnv1a(mixed)) + "\n";
  CHECK_THROWS(parse_point(mixed));
}

TEST_CASE("every truncation and any flipped byte of a point file is detected as torn") {
  const PointResult r = testing::fake_result(some_spec());
  StoredPoint p{.status = PointStatus::ok,
                .key = r.spec.key(),
                .spec_hash = spec_hash(r.spec),
                .plan_name = "small",
                .message = {},
                .host = "h",
                .finished_utc = "t",
                .build = "test",
                .result = r};
  const std::string text = format_point(p);
  for (std::size_t n = 0; n < text.size(); ++n) {
    CHECK_THROWS_AS((void)parse_point(std::string_view(text).substr(0, n)), std::runtime_error);
  }
  for (std::size_t i = 0; i < text.size(); i += 7) {
    std::string bad = text;
    bad[i] = bad[i] == '7' ? '8' : '7';
    CHECK_THROWS_AS((void)parse_point(bad), std::runtime_error);
  }
}

TEST_CASE("lookup tells missing, finished, failed, torn and foreign files apart") {
  const auto dir = testing::scratch("store-lookup");
  const Store store(dir / "store");
  store.create();
  const PointSpec spec = some_spec();
  CHECK(store.lookup(spec).state == Lookup::State::missing);

  store.write_ok(testing::fake_result(spec), "small");
  const Lookup ok = store.lookup(spec);
  REQUIRE(ok.state == Lookup::State::ok);
  CHECK(ok.point.result.spec.key() == spec.key());
  // Atomic write: only the point file remains, no temporary.
  CHECK(testing::stored_keys(store.dir()) == std::vector<std::string>{spec.key()});
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(store.dir())) ++files;
  CHECK(files == 1);

  // The same key with a different resolution is another computation: foreign.
  PointSpec changed = spec;
  changed.resolution["rock.radius_mm"] = 0.6;
  REQUIRE(changed.key() == spec.key());
  const Lookup foreign = store.lookup(changed);
  CHECK(foreign.state == Lookup::State::foreign);
  CHECK(foreign.problem.find("spec hash") != std::string::npos);

  const std::string text = testing::read_file(store.point_file(spec.key()));
  testing::write_file(store.point_file(spec.key()), text.substr(0, text.size() / 2));
  const Lookup torn = store.lookup(spec);
  CHECK(torn.state == Lookup::State::torn);
  CHECK(torn.problem.find(spec.key()) != std::string::npos);

  store.write_failed(spec, "small", "boom");
  const Lookup failed = store.lookup(spec);
  CHECK(failed.state == Lookup::State::failed);
  CHECK(failed.point.message == "boom");
}

TEST_CASE("running markers carry pid and host; a dead process's marker is stale") {
  const auto dir = testing::scratch("store-markers");
  const Store store(dir);
  store.mark_running("alive");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  testing::wait_child(child);  // reaped: this pid no longer exists
  testing::write_file(store.marker_file("dead"), "pid " + std::to_string(child) + "\nhost " + host_name() +
                                                     "\nstarted_utc 2026-01-01T00:00:00Z\n");
  auto markers = store.running();
  std::sort(markers.begin(), markers.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  REQUIRE(markers.size() == 2);
  CHECK(markers[0].key == "alive");
  CHECK(markers[0].pid == static_cast<long>(::getpid()));
  CHECK(markers[0].host == host_name());
  CHECK_FALSE(markers[0].stale);
  CHECK(markers[1].key == "dead");
  CHECK(markers[1].stale);
  store.clear_running("alive");
  CHECK(store.running().size() == 1);

  // Another host's temporary: kept unless the caller holds the store lock (test_store_lock.cpp).
  testing::write_file(dir / ".x.point.tmp-h-1", "partial");
  CHECK(store.remove_temporaries() == 0);
  CHECK(store.remove_temporaries(true) == 1);
  CHECK_FALSE(std::filesystem::exists(dir / ".x.point.tmp-h-1"));
}
