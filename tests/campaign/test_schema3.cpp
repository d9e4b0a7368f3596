// Table schema 3 from the store (docs/formats.md): closed nodes, per-seed values and states, the
// conventional reference grid of the [conventional] points; the HDF5 round trip; trimming keeps closed
// nodes and slices the new datasets with the table. The fake runner's values are known exactly
// (fake_result), so every dataset is compared with what the store holds.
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
using surrogate::SeedCode;

namespace {

/// The small plan (2 meshes × c 8 × E 24, 32 × τ 0.3, 0.75, 1.2 × σ 10-50 × 2 seeds), the fake closing
/// τ < 0.5 above 25 MPa, plus conventional layers at τ 0.3 and 1.
Plan schema3_plan(const std::string& name) {
  const auto dir = testing::scratch(name);
  const std::string text =
      testing::small_plan(dir, "fake_closed_above_MPa = 25\n") + "[conventional]\ntau = [0.3, 1.0]\n";
  return parse_plan(text, (dir / "small.toml").string());
}

Assembly run_fake(const Plan& plan) {
  RunOptions o;
  o.jobs = 2;
  return run_local(plan, testing::fake_runner({}), o).assembly;
}

/// The point of `plan` at these coordinates (conventional: a uniform layer).
PointSpec spec_at(const Plan& plan, bool conventional, std::size_t im, std::size_t ie, double tau,
                  std::uint64_t seed) {
  for (const PointSpec& p : expand(plan)) {
    if (p.conventional() == conventional && p.mesh == plan.meshes[im].label &&
        p.modulus_Pa == plan.modulus_Pa[ie] && p.tau == tau && p.seed == seed)
      return p;
  }
  FAIL("no such point");
  return {};
}

}  // namespace

TEST_CASE("schema 3: closed nodes, per-seed values and the conventional grid hold what the store holds") {
  const Plan plan = schema3_plan("schema3");
  const Assembly a = run_fake(plan);
  REQUIRE(a.points_ok == expand(plan).size());
  const surrogate::Table& t = a.table;
  const auto& ax = t.axes;
  REQUIRE(t.per_seed.seeds == plan.seeds);
  const std::size_t ns = plan.seeds.size();
  std::size_t closed = 0;
  for (std::size_t im = 0; im < ax.mesh.size(); ++im)
    for (std::size_t ie = 0; ie < ax.modulus_Pa.size(); ++ie)
      for (std::size_t it = 0; it < ax.tau.size(); ++it)
        for (std::size_t k = 0; k < ax.stress_Pa.size(); ++k) {
          const std::size_t n = ax.index(im, 0, ie, it, k);
          const bool shut = plan.tau[it] < 0.5 && plan.stages_Pa[k] > 25e6;  // the fake's record ended
          CAPTURE(n);
          CHECK(t.is_closed(n) == shut);
          CHECK(t.valid[n] == (shut ? 0 : 1));
          closed += shut ? 1 : 0;
          double mean_phi = 0;
          for (std::uint64_t s = 1; s <= ns; ++s) {
            const std::size_t at = n * ns + (s - 1);
            CHECK(t.per_seed.state[at] ==
                  static_cast<unsigned char>(shut ? SeedCode::closed : SeedCode::open));
            if (shut) {
              CHECK(std::isnan(t.per_seed.values[static_cast<int>(Field::porosity)][at]));
              continue;
            }
            const PointResult r = testing::fake_result(spec_at(plan, false, im, ie, plan.tau[it], s));
            CHECK(t.per_seed.values[static_cast<int>(Field::porosity)][at] == r.stages[k].porosity);
            CHECK(t.per_seed.values[static_cast<int>(Field::channel_aperture)][at] ==
                  r.stages[k].channel_aperture_m);
            CHECK(t.per_seed.values[static_cast<int>(Field::initial_bonds)][at] == r.initial_bonds);
            mean_phi += r.stages[k].porosity / static_cast<double>(ns);
          }
          if (shut) {
            CHECK(std::isnan(t.at(Field::porosity, n)));
            CHECK(t.seeds[n] == 0);
          } else {
            CHECK(t.at(Field::porosity, n) == doctest::Approx(mean_phi).epsilon(1e-14));
          }
        }
  CHECK(a.closed_nodes == closed);
  CHECK(a.valid_nodes + a.closed_nodes == a.nodes);

  // The conventional grid: its own τ axis (the plan's), the layers' porosity and aperture per seed.
  REQUIRE(t.conventional.has_value());
  const surrogate::ConventionalGrid& c = *t.conventional;
  CHECK(c.axes.tau == plan.conventional_tau);
  CHECK(c.axes.stress_Pa == ax.stress_Pa);
  CHECK(a.conventional_nodes == c.axes.size());
  for (std::size_t ic = 0; ic < 2; ++ic) {
    for (std::size_t k = 0; k < ax.stress_Pa.size(); ++k) {
      const std::size_t n = c.axes.index(1, 0, 1, ic, k);  // 20/40, E 32 GPa
      const bool shut = plan.conventional_tau[ic] < 0.5 && plan.stages_Pa[k] > 25e6;
      CHECK(c.closed[n] == (shut ? 1 : 0));
      CHECK(c.valid[n] == (shut ? 0 : 1));
      if (shut) continue;
      const PointResult r1 = testing::fake_result(spec_at(plan, true, 1, 1, plan.conventional_tau[ic], 1));
      const PointResult r2 = testing::fake_result(spec_at(plan, true, 1, 1, plan.conventional_tau[ic], 2));
      CHECK(c.seed_porosity[n * ns] == r1.stages[k].porosity);
      CHECK(c.seed_thickness[n * ns + 1] == r2.stages[k].channel_aperture_m);
      CHECK(c.thickness[n] ==
            doctest::Approx(0.5 * (r1.stages[k].channel_aperture_m + r2.stages[k].channel_aperture_m))
                .epsilon(1e-14));
      CHECK(c.seeds[n] == 2);
    }
  }

  // Written and read back: the same table, schema 3, every new dataset included.
  const surrogate::Table back = surrogate::read_table(plan.output);
  CHECK(back.provenance.schema_version == 3);
  CHECK(testing::table_difference(back, t).empty());
}

TEST_CASE("schema 3: the trimmed table keeps closed nodes (answers, not holes) and slices the new datasets") {
  const Plan plan = schema3_plan("schema3-trim");
  Assembly a = run_fake(plan);
  // One unconverged-looking hole: E 24 GPa, 40/70, τ 0.75, σ 50 — the trimmer must drop E 24 or σ 50.
  const std::size_t hole = a.table.axes.index(0, 0, 0, 1, 4);
  a.table.valid[hole] = 0;
  const surrogate::Table r = trim_to_valid(a.table);
  CHECK(r.axes.tau.size() == 3);  // τ 0.3 stays: its closed nodes are not holes
  CHECK(r.has_closed());
  for (std::size_t n = 0; n < r.axes.size(); ++n) CHECK((r.valid[n] != 0 || r.is_closed(n)));
  REQUIRE(r.conventional.has_value());
  CHECK(r.conventional->axes.stress_Pa == r.axes.stress_Pa);
  CHECK(r.conventional->axes.modulus_Pa == r.axes.modulus_Pa);
  CHECK(r.conventional->axes.tau == plan.conventional_tau);
  CHECK(r.per_seed.values[0].size() == r.axes.size() * plan.seeds.size());
  // A kept node's per-seed values are the full grid's.
  const std::size_t it = 2, k = 0;
  const std::size_t from = a.table.axes.index(1, 0, 1, it, k);
  const std::size_t to = r.axes.index(r.axes.mesh.size() - 1, 0, r.axes.modulus_Pa.size() - 1, it, k);
  CHECK(r.per_seed.values[1][to * 2 + 1] == a.table.per_seed.values[1][from * 2 + 1]);
  surrogate::validate_response(r);
}

// The "N points" of `campaign run` (RunSummary::total) and `campaign status` counted only the channel-cell
// points of a plan with [conventional] (24 of 40 here) while the run computed all 40.
TEST_CASE("run and status count the conventional points in the plan's total") {
  const Plan plan = schema3_plan("schema3-total");
  REQUIRE(plan.point_count() == 24);
  REQUIRE(plan.conventional_point_count() == 16);
  CHECK(plan.total_point_count() == expand(plan).size());
  const CampaignStatus before = campaign_status(plan);
  CHECK(before.total == 40);
  CHECK(before.left == 40);
  RunOptions o;
  o.jobs = 2;
  const RunSummary s = run_local(plan, testing::fake_runner({}), o);
  CHECK(s.total == 40);
  CHECK(s.computed == 40);
  CHECK(s.already_done + s.computed == s.total);
  const CampaignStatus after = campaign_status(plan);
  CHECK(after.total == 40);
  CHECK(after.done == 40);
}
