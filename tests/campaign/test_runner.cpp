// Local runner and assembly: thread-count independence, assembled statistics, failures, unconverged
// stages, torn files, τ consistency, status.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "campaign/assemble.hpp"
#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
#include "campaign_test_util.hpp"
#include "fake_runner.hpp"
#include "surrogate/table_io.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;
using surrogate::Field;

namespace {

Plan plan_in(const std::string& name, const std::string& extra_resolution = "") {
  const auto dir = testing::scratch(name);
  return parse_plan(testing::small_plan(dir, extra_resolution), (dir / "small.toml").string());
}

RunSummary run(const Plan& plan, unsigned jobs, testing::FakeOptions fake = {}, bool retry_failed = false) {
  RunOptions o;
  o.jobs = jobs;
  o.retry_failed = retry_failed;
  return run_local(plan, testing::fake_runner(std::move(fake)), o);
}

}  // namespace

TEST_CASE("the table does not depend on the number of worker threads") {
  const Plan a = plan_in("jobs1");
  const Plan b = plan_in("jobs2");
  const RunSummary sa = run(a, 1, {.sleep_ms = 0, .log_file = {}, .fail_key = {}});
  const RunSummary sb =
      run(b, 2, {.sleep_ms = 5, .log_file = {}, .fail_key = {}});  // sleeps shuffle finish order
  CHECK(sa.computed == 24);
  CHECK(sb.computed == 24);
  CHECK(sa.failed == 0);
  CHECK(sa.assembly.valid_nodes == sa.assembly.nodes);
  // The plans differ only in their directories, which are part of the plan text: compare the rest.
  surrogate::Table ta = sa.assembly.table, tb = sb.assembly.table;
  tb.provenance.plan_text = ta.provenance.plan_text;
  CHECK(testing::table_difference(ta, tb).empty());
  // What was written is what was assembled (HDF5 round trip through surrogate::read_table).
  const surrogate::Table fa = surrogate::read_table(a.output), fb = surrogate::read_table(b.output);
  CHECK(testing::table_difference(fa, ta).empty());
  surrogate::Table fb2 = fb;
  fb2.provenance.plan_text = fa.provenance.plan_text;
  CHECK(testing::table_difference(fa, fb2).empty());
  CHECK(fa.provenance.rock_model == "fake rock");
  CHECK(fa.provenance.plan_text == a.text);
  CHECK_FALSE(fa.provenance.git_commit.empty());
}

TEST_CASE("nodes hold the mean and sample spread over seeds; the τ axis holds the actual cell τ") {
  const Plan p = plan_in("stats");
  const Assembly a = run(p, 2).assembly;
  const auto& t = a.table;
  const auto pts = expand(p);
  for (std::size_t it = 0; it < p.tau.size(); ++it) {
    CHECK(t.axes.tau[it] == testing::fake_result(pts[2 * it]).tau_actual);
    CHECK(t.axes.tau[it] != p.tau[it]);
  }
  // Node (mesh 1, c 0, E 1, τ 2, σ 3): seeds are points 2·(((1·1+0)·2+1)·3+2) and the next one.
  const std::size_t first = 2 * (((1 * 1 + 0) * 2 + 1) * 3 + 2);
  const PointResult s1 = testing::fake_result(pts[first]), s2 = testing::fake_result(pts[first + 1]);
  REQUIRE(s1.spec.seed != s2.spec.seed);
  const std::size_t flat = t.axes.index(1, 0, 1, 2, 3);
  const double x1 = s1.stages[3].channel_aperture_m, x2 = s2.stages[3].channel_aperture_m;
  REQUIRE(x1 != x2);
  CHECK(t.at(Field::channel_aperture, flat) == doctest::Approx(0.5 * (x1 + x2)).epsilon(1e-15));
  // Sample standard deviation of two values: |x1 − x2| / √2.
  CHECK(t.spread[static_cast<int>(Field::channel_aperture)][flat] ==
        doctest::Approx(std::abs(x1 - x2) / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(t.at(Field::initial_bonds, flat) == doctest::Approx(0.5 * (s1.initial_bonds + s2.initial_bonds)));
  CHECK(t.seeds[flat] == 2);
  CHECK(t.valid[flat] == 1);
}

TEST_CASE("a failing point is recorded with its message, masked in the table and not retried by default") {
  const Plan p = plan_in("failing");
  const auto pts = expand(p);
  const std::string bad = pts[9].key();  // mesh 0, c 0, E 1, τ 1, seed 2
  const RunSummary s = run(p, 2, {.sleep_ms = 0, .log_file = {}, .fail_key = bad});
  CHECK(s.computed == 23);
  CHECK(s.failed == 1);
  REQUIRE(s.assembly.failed_keys == std::vector<std::string>{bad});
  const auto& t = s.assembly.table;
  for (std::size_t k = 0; k < p.stages_Pa.size(); ++k) {
    const std::size_t flat = t.axes.index(0, 0, 1, 1, k);
    CHECK(t.valid[flat] == 0);
    CHECK(t.seeds[flat] == 1);  // the other seed's data are kept, marked invalid
    CHECK(t.valid[t.axes.index(0, 0, 1, 0, k)] == 1);
  }
  CHECK(s.assembly.valid_nodes == s.assembly.nodes - p.stages_Pa.size());

  const CampaignStatus st = campaign_status(p);
  CHECK(st.total == 24);
  CHECK(st.done == 23);
  CHECK(st.failed == 1);
  CHECK(st.left == 0);
  REQUIRE(st.failed_keys == std::vector<std::string>{bad});
  CHECK(st.failed_messages[0] == "fake failure for " + bad);

  const auto log = testing::scratch("failing-log") / "log";
  const RunSummary again = run(p, 1, {.sleep_ms = 0, .log_file = log.string(), .fail_key = {}});
  CHECK(again.computed == 0);
  CHECK(testing::logged_keys(log).empty());
  const RunSummary retried = run(p, 1, {.sleep_ms = 0, .log_file = log.string(), .fail_key = {}}, true);
  CHECK(retried.computed == 1);
  CHECK(testing::logged_keys(log) == std::vector<std::string>{bad});
  CHECK(retried.assembly.valid_nodes == retried.assembly.nodes);
}

TEST_CASE("unconverged stages are kept but masked") {
  const Plan p = plan_in("unconverged", "fake_unconverged_above_MPa = 35\n");
  const Assembly a = run(p, 2).assembly;
  for (std::size_t k = 0; k < p.stages_Pa.size(); ++k) {
    const std::size_t flat = a.table.axes.index(1, 0, 0, 2, k);
    CHECK(a.table.valid[flat] == (p.stages_Pa[k] <= 35e6 ? 1 : 0));
    CHECK(std::isfinite(a.table.at(Field::porosity, flat)));
  }
}

TEST_CASE("assembly lists the points whose rock plates lost bonds, with the first stress where they did") {
  const Plan p = plan_in("rockfail", "fake_rock_failures_above_MPa = 35\n");
  const Assembly a = run(p, 2).assembly;
  std::size_t seed2 = 0;
  for (const PointSpec& s : expand(p)) seed2 += s.seed == 2 ? 1 : 0;
  REQUIRE(seed2 > 0);
  CHECK(a.rock_failures.size() == seed2);
  CHECK(a.rock_failures_unknown == 0);
  double first_above = 0;
  for (double s : p.stages_Pa) {
    if (s > 35e6) {
      first_above = s;
      break;
    }
  }
  for (const auto& f : a.rock_failures) {
    CHECK(f.key.ends_with("_s2"));
    CHECK(f.first_stress_Pa == first_above);
    CHECK(f.count == std::floor(p.stages_Pa.back() / 10e6) + 1);  // the last stage's counts, not a sum
  }
  CHECK(a.valid_nodes == a.nodes);  // a quality signal, not a validity rule
  CHECK(run(plan_in("rockfree"), 1).assembly.rock_failures.empty());
}

TEST_CASE("assembly lists the points whose fracture closed; their higher nodes are invalid, the rest valid") {
  const Plan p = plan_in("closed", "fake_closed_above_MPa = 25\n");  // the fake closes τ 0.3 above 25 MPa
  const Assembly a = run(p, 2).assembly;
  std::size_t small_tau = 0;
  for (const PointSpec& s : expand(p)) small_tau += s.tau < 0.5 ? 1 : 0;
  REQUIRE(small_tau > 0);
  CHECK(a.points_ok == expand(p).size());  // closed points are finished points, not failed or missing
  CHECK(a.closures.size() == small_tau);
  for (const auto& c : a.closures) {
    CHECK(c.key.find("_t0.3_") != std::string::npos);
    CHECK(c.closed_at_Pa == 30e6);  // stages 10, 20 recorded; 30 MPa is the first not loaded
  }
  const auto& ax = a.table.axes;
  for (std::size_t k = 0; k < p.stages_Pa.size(); ++k) {
    CHECK(a.table.valid[ax.index(0, 0, 0, 0, k)] == (p.stages_Pa[k] <= 25e6 ? 1 : 0));  // τ 0.3
    CHECK(a.table.valid[ax.index(0, 0, 0, 1, k)] == 1);                                 // τ 0.75
  }
  CHECK(run(plan_in("open"), 1).assembly.closures.empty());
}

TEST_CASE(
    "a node with one seed outside the conductivity model (porosity 0) is invalid and its point listed") {
  // Seed 1 of the τ 0.3 points records φ = 0 from 30 MPa; seed 2 stays porous, so the seeds' mean
  // (about 0.2) would pass a rule on the mean: the rule must look at every seed.
  const Plan p = plan_in("solid", "fake_solid_above_MPa = 25\n");
  const Assembly a = run(p, 2).assembly;
  std::size_t solid = 0;
  for (const PointSpec& s : expand(p)) solid += (s.tau < 0.5 && s.seed == 1) ? 1 : 0;
  REQUIRE(solid > 0);
  CHECK(a.points_ok == expand(p).size());
  CHECK(a.closures.empty());
  REQUIRE(a.outside_model.size() == solid);
  std::size_t above = 0;
  for (double s : p.stages_Pa) above += s > 25e6 ? 1 : 0;
  REQUIRE(above > 0);
  for (const auto& o : a.outside_model) {
    CHECK(o.key.find("_t0.3_") != std::string::npos);
    CHECK(o.key.ends_with("_s1"));
    CHECK(o.first_stress_Pa == 30e6);
    CHECK(o.porosity == 0);
    CHECK(o.channel_aperture_m > 0);
    CHECK(o.stages == above);
  }
  const auto& ax = a.table.axes;
  for (std::size_t k = 0; k < p.stages_Pa.size(); ++k) {
    const std::size_t n = ax.index(0, 0, 0, 0, k);  // τ 0.3
    CHECK(a.table.valid[n] == (p.stages_Pa[k] <= 25e6 ? 1 : 0));
    if (p.stages_Pa[k] > 25e6) {
      CHECK(a.table.values[static_cast<int>(surrogate::Field::porosity)][n] > 0);  // the mean alone passes
    }
    CHECK(a.table.valid[ax.index(0, 0, 0, 1, k)] == 1);  // τ 0.75
  }
  CHECK(a.valid_nodes + solid * above == a.nodes);  // one seed-1 point per (mesh, c, E) group at τ 0.3
}

TEST_CASE("per-mesh tables: a mesh the main table lacks gets its own fully valid table, the others none") {
  // The core is 40/70 (both E); one 20/40 point at 24 GPa fails, so 20/40 cannot join the main table
  // (trading 24 GPa for it would not give more nodes). The 20/40 table is grown from 20/40 instead.
  const auto dir = testing::scratch("per-mesh");
  std::string text = testing::small_plan(dir);
  const std::string anchor = "\n[meshes.";
  REQUIRE(text.find(anchor) != std::string::npos);
  text.insert(text.find(anchor), "\ntrim_table = true\noutput_per_mesh = \"" +
                                     (dir / "table-{mesh}.h5").string() +
                                     "\"\n[[priority]]\nmesh = [\"40/70\"]\n");
  const Plan p = parse_plan(text, (dir / "small.toml").string());
  CHECK(p.per_mesh_file("20/40") == dir / "table-20-40.h5");
  testing::write_file(dir / "table-40-70.h5", "stale");  // a file of an older store: must not survive
  const std::string bad = "m20-40_c8_E24_t0.75_s1";
  run(p, 2, {.sleep_ms = 0, .log_file = {}, .fail_key = bad});
  const Assembly a = assemble_and_write(p, Store(p.store));
  REQUIRE(a.per_mesh.size() == 2);
  const surrogate::Table main = surrogate::read_table(p.output);
  REQUIRE(main.axes.mesh.size() == 1);
  CHECK(main.axes.mesh[0].label == "40/70");
  CHECK(main.axes.modulus_Pa.size() == 2);
  CHECK(a.per_mesh[0].mesh == "40/70");
  CHECK_FALSE(a.per_mesh[0].written);
  CHECK(a.per_mesh[0].shape.find("holds 40/70") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "table-40-70.h5"));
  CHECK(a.per_mesh[1].mesh == "20/40");
  REQUIRE(a.per_mesh[1].written);
  const surrogate::Table m = surrogate::read_table(dir / "table-20-40.h5");
  CHECK(m.axes.has_mesh("20/40"));
  for (unsigned char v : m.valid) CHECK(v == 1);
  CHECK(a.per_mesh[1].shape == shape_text(m.axes));
}

TEST_CASE("a torn store file is reported and recomputed; nothing else is") {
  const Plan p = plan_in("torn");
  const RunSummary first = run(p, 2);
  const std::string key = expand(p)[5].key();
  const Store store(p.store);
  const std::string text = testing::read_file(store.point_file(key));
  testing::write_file(store.point_file(key), text.substr(0, text.size() - 10));
  CHECK(campaign_status(p).left == 1);
  CHECK(campaign_status(p).torn.size() == 1);

  const auto log = testing::scratch("torn-log") / "log";
  const RunSummary second = run(p, 2, {.sleep_ms = 0, .log_file = log.string(), .fail_key = {}});
  CHECK(second.already_done == 23);
  CHECK(second.computed == 1);
  REQUIRE(second.recomputed.size() == 1);
  CHECK(second.recomputed[0].find(key) != std::string::npos);
  CHECK(testing::logged_keys(log) == std::vector<std::string>{key});
  CHECK(testing::table_difference(first.assembly.table, second.assembly.table).empty());
}

TEST_CASE("assembly refuses points whose actual τ disagree for the same nominal τ") {
  const Plan p = plan_in("tau-mismatch");
  run(p, 1);
  const auto pts = expand(p);
  PointResult r = testing::fake_result(pts[3]);
  r.tau_actual *= 1.0 + 1e-6;
  Store(p.store).write_ok(r, p.name);
  try {
    (void)assemble(p, Store(p.store));
    FAIL("assembly accepted inconsistent tau_actual");
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    CHECK(msg.find(pts[3].key()) != std::string::npos);
    CHECK(msg.find("tau_actual") != std::string::npos);
  }
  r.tau_actual = testing::fake_result(pts[3]).tau_actual * (1.0 + 1e-12);  // within tolerance
  Store(p.store).write_ok(r, p.name);
  CHECK_NOTHROW((void)assemble(p, Store(p.store)));
}

TEST_CASE("status of an unstarted plan and assembly of an empty store") {
  const Plan p = plan_in("empty");
  const CampaignStatus st = campaign_status(p);
  CHECK(st.total == 24);
  CHECK(st.left == 24);
  CHECK(st.done + st.failed + st.running == 0);
  const Assembly a = assemble(p, Store(p.store));
  CHECK(a.points_missing == 24);
  CHECK(a.valid_nodes == 0);
  CHECK(a.table.axes.tau == p.tau);  // no finished point: nominal τ
}

TEST_CASE("the launcher's world size is read from the MPI and Slurm environments") {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_STEP_ID", "SLURM_NTASKS"}) {
    ::unsetenv(v);
  }
  CHECK(launch_world_size() == 1);
  ::setenv("OMPI_COMM_WORLD_SIZE", "3", 1);
  CHECK(launch_world_size() == 3);
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  ::setenv("SLURM_NTASKS", "8", 1);
  CHECK(launch_world_size() == 1);  // an allocation, but not inside an srun step
  ::setenv("SLURM_STEP_ID", "0", 1);
  CHECK(launch_world_size() == 8);
  ::unsetenv("SLURM_STEP_ID");
  ::unsetenv("SLURM_NTASKS");
  ::setenv("PMI_SIZE", "junk", 1);
  CHECK(launch_world_size() == 1);
  ::unsetenv("PMI_SIZE");
}
