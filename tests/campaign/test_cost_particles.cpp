// The cost model's particle count (campaign/cost.hpp, channel_point.hpp particle_count_proxy): a mesh
// (or c) with no stored point is scaled from the timed ones by its particle count, closed-form checks;
// and `campaign status` on the v2 plan's meshes with only 40/70 points stored.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "campaign/channel_point.hpp"
#include "campaign/cost.hpp"
#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
#include "campaign/store.hpp"
#include "campaign_test_util.hpp"
#include "dem_engine/material_file.hpp"
#include "fake_runner.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;

namespace {

PointSpec spec(const std::string& mesh, double tau, double c = 8, bool uniform = false) {
  PointSpec p;
  p.mesh = mesh;
  p.concentration_kg_m2 = c;
  p.tau = tau;
  p.seed = 1;
  if (uniform) p.resolution["cell.layout"] = dem::ConfigValue{std::string("uniform")};
  return p;
}

// A particle count N = n_mesh * c, and a cost t = k * N * B_tau: the fit recovers every cell.
const std::map<std::string, double> n_mesh{{"40/70", 1000.0}, {"30/50", 340.0}, {"20/40", 125.0}};
const std::map<double, double> b_tau{{0.1, 3.0}, {0.45, 1.0}, {1.5, 1.4}};
constexpr double k = 0.02;

double particles(const PointSpec& p) { return n_mesh.at(p.mesh) * p.concentration_kg_m2; }
double cost(const PointSpec& p) { return k * particles(p) * b_tau.at(p.tau); }

/// Mean r³ of radii uniform in [r0, r1] (dem_engine/resource_estimate.hpp).
double mean_r3(double r0, double r1) { return (std::pow(r1, 4) - std::pow(r0, 4)) / (4.0 * (r1 - r0)); }

const std::string v2_plan = std::string(CHANFRAC_SOURCE_DIR) + "/data/plans/v2.toml";

}  // namespace

TEST_CASE("a mesh with no stored point is scaled from the stored meshes by its particle count") {
  CostModel m(particles), plain;
  for (const double c : {6.0, 8.0})
    for (const auto& [tau, b] : b_tau) {
      m.add(spec("40/70", tau, c), cost(spec("40/70", tau, c)));
      plain.add(spec("40/70", tau, c), cost(spec("40/70", tau, c)));
    }
  CHECK(m.has_particle_count());
  CHECK(m.mesh_timed("40/70"));
  CHECK_FALSE(m.mesh_timed("20/40"));
  CHECK(m.particles(spec("30/50", 0.45)) == doctest::Approx(340.0 * 8));
  // Timed cells: their medians, with or without the particle count.
  CHECK(m.predict(spec("40/70", 0.1, 6)) == doctest::Approx(cost(spec("40/70", 0.1, 6))).epsilon(1e-12));
  for (const auto& [tau, b] : b_tau) {
    for (const char* mesh : {"30/50", "20/40"}) {
      CAPTURE(mesh);
      CAPTURE(tau);
      // 1/8 of the particles, 1/8 of the cost (the 40/70 points' cost per particle).
      CHECK(m.predict(spec(mesh, tau)) == doctest::Approx(cost(spec(mesh, tau))).epsilon(1e-9));
      // Without a particle count the untimed mesh costs what the timed one does: the old estimate.
      CHECK(plain.predict(spec(mesh, tau)) == doctest::Approx(cost(spec("40/70", tau))).epsilon(1e-9));
    }
    // A concentration never timed is scaled by its particles too (N ∝ c here), not the mean c term.
    CHECK(m.predict(spec("40/70", tau, 10)) == doctest::Approx(cost(spec("40/70", tau, 10))).epsilon(1e-9));
    CHECK(m.predict(spec("20/40", tau, 4)) == doctest::Approx(cost(spec("20/40", tau, 4))).epsilon(1e-9));
  }
  // A point the particle count cannot size (≤ 0 or NaN) is read as N = 1, never NaN.
  CostModel odd([](const PointSpec& p) { return p.mesh == "20/40" ? std::nan("") : 100.0; });
  odd.add(spec("40/70", 0.45), 10.0);
  CHECK(odd.particles(spec("20/40", 0.45)) == 1.0);
  CHECK(std::isfinite(odd.predict(spec("20/40", 0.45))));
}

TEST_CASE("conventional points are their own cells: predicted from channel cells until one is timed") {
  CostModel m(particles);
  for (const auto& [tau, b] : b_tau) m.add(spec("40/70", tau), cost(spec("40/70", tau)));
  CHECK_FALSE(m.conventional_timed());
  // No conventional point timed: the channel cell of the same mesh, c and τ (the same proppant mass).
  CHECK(m.predict(spec("40/70", 0.45, 8, true)) == doctest::Approx(cost(spec("40/70", 0.45))).epsilon(1e-9));
  m.add(spec("40/70", 0.45, 8, true), 0.25 * cost(spec("40/70", 0.45)));  // a layer costs a quarter
  CHECK(m.conventional_timed());
  CHECK(m.predict(spec("40/70", 0.45)) == doctest::Approx(cost(spec("40/70", 0.45))).epsilon(1e-12));
  CHECK(m.predict(spec("40/70", 0.45, 8, true)) ==
        doctest::Approx(0.25 * cost(spec("40/70", 0.45))).epsilon(1e-12));
  // The layout term carries the quarter to the other τ and, with the particles, to the other meshes.
  CHECK(m.predict(spec("40/70", 1.5, 8, true)) ==
        doctest::Approx(0.25 * cost(spec("40/70", 1.5))).epsilon(1e-9));
  CHECK(m.predict(spec("20/40", 1.5, 8, true)) ==
        doctest::Approx(0.25 * cost(spec("20/40", 1.5))).epsilon(1e-9));
}

TEST_CASE("particle_count_proxy: the resource estimate's grains, c × pillar area / mean grain mass") {
  const Plan plan = load_plan(v2_plan);
  const ParticleCount n = particle_count_proxy(plan);
  const dem::Material proppant = dem::find_material(dem::load_materials(plan.materials.string()), "proppant");
  const double r_pillar = 5e-3;  // v2: cell.geometry "fixed-radius", pillar_radius_mm = 5; half-space rock
  std::map<std::string, double> per_mesh;
  for (const PointSpec& p : expand(plan)) {
    const double grain =
        proppant.density * 4.0 / 3.0 * std::numbers::pi * mean_r3(0.5 * p.d_min_m, 0.5 * p.d_max_m);
    const double expected = p.concentration_kg_m2 * std::numbers::pi * r_pillar * r_pillar / grain;
    if (p.concentration_kg_m2 == 8 && !p.conventional()) per_mesh[p.mesh] = n(p);
    REQUIRE(n(p) == doctest::Approx(expected).epsilon(1e-12));
  }
  REQUIRE(per_mesh.size() == 3);
  // The catalogue's 40/70 : 30/50 : 20/40 sizes are 1 : 1.43 : 2, so 1 : 0.34 : 0.125 of the particles.
  CHECK(per_mesh["20/40"] / per_mesh["40/70"] == doctest::Approx(0.125).epsilon(0.02));
  CHECK(per_mesh["30/50"] / per_mesh["40/70"] == doctest::Approx(0.34).epsilon(0.03));
  // A plan whose material file is not there has no particle count, and says why.
  Plan broken = plan;
  broken.materials = "/nonexistent/materials.mat";
  std::string why;
  const CostModel m = plan_cost_model(broken, &why);
  CHECK_FALSE(m.has_particle_count());
  CHECK(why.find("/nonexistent/materials.mat") != std::string::npos);
  CHECK(plan_cost_model(plan, &why).has_particle_count());
}

TEST_CASE("campaign status on the v2 meshes with only 40/70 stored: the others scaled by particles") {
  const auto dir = testing::scratch("cost_particles_status");
  Plan plan = load_plan(v2_plan);
  plan.store = dir / "store";
  std::vector<PointSpec> stored;
  for (const PointSpec& p : expand(plan))
    if (p.mesh == "40/70" && !p.conventional() && p.modulus_Pa == 10e9 && p.concentration_kg_m2 == 8)
      stored.push_back(p);
  REQUIRE(stored.size() == 30);  // 10 τ × 3 seeds, each stored by the fake at 1 ms
  run_pool(stored, testing::fake_runner({}), Store(plan.store), plan.name, 1, 0, 1, {});
  const CampaignStatus st = campaign_status(plan);
  CHECK(st.done == 30);
  CHECK(st.no_particle_count.empty());
  REQUIRE(st.meshes.size() == 3);
  std::map<std::string, CampaignStatus::MeshEstimate> by;
  for (const auto& m : st.meshes) by[m.mesh] = m;
  CHECK(by["40/70"].timed);
  CHECK_FALSE(by["30/50"].timed);
  CHECK_FALSE(by["20/40"].timed);
  CHECK(by["20/40"].left == 600 + 180);  // 3 × 4 c × 5 E × 10 τ × 3 seeds / 3 meshes, + conventional
  CHECK(st.conventional_left);
  CHECK_FALSE(st.conventional_timed);
  // c 8 of 40/70 is timed: 1 ms a point; c 4, 6, 10 scale by c; the other meshes by their particles.
  // Every point left: 1 ms × N(point) / N(40/70, c 8).
  const double n_ref = by["40/70"].particles * 8.0 / 7.0;  // the mean over c 4..10 (mean c 7) → at c 8
  double expected = 0;
  const ParticleCount n = particle_count_proxy(plan);
  for (const PointSpec& p : expand(plan)) {
    if (std::find_if(stored.begin(), stored.end(), [&](const PointSpec& s) { return s.key() == p.key(); }) ==
        stored.end())
      expected += 0.001 * n(p) / n_ref;
  }
  CHECK(st.seconds_left_one_worker == doctest::Approx(expected).epsilon(1e-6));
  double g2040 = 0;
  std::size_t p2040 = 0;
  for (const auto& g : st.left_groups) {
    if (g.mesh != "20/40") continue;
    g2040 += g.seconds;
    p2040 += g.points;
  }
  REQUIRE(p2040 == 780);
  CHECK(g2040 / 780 == doctest::Approx(0.001 * by["20/40"].particles / n_ref).epsilon(1e-6));
}
