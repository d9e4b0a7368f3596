// Table schema 3 end to end on the real channel-cell DEM (docs/formats.md): a tiny CI-size plan with a
// channel point that stays open (τ 1), one whose fracture closes (τ 0.1, loading.stop_when_closed) and a
// conventional reference layer ([conventional] τ 1): `chanfrac campaign run` → the table's closed mask,
// per-seed and conventional datasets hold exactly what the store's point files hold → `chanfrac design`
// takes the conventional reference from the table. Three coarse points: about 30 s of CPU.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "campaign/campaign_test_util.hpp"
#include "campaign/plan.hpp"
#include "campaign/store.hpp"
#include "model/conductivity.hpp"
#include "model/mesh.hpp"
#include "surrogate/table_io.hpp"

namespace fs = std::filesystem;
using namespace chanfrac;
using surrogate::Field;
using testing::read_file;
using testing::run_child;

namespace {

const std::string exe = CHANFRAC_EXE;

/// data/plans/ci.toml's resolution with τ 0.1 and 1, σ 10-50 MPa, stop_when_closed and [conventional].
std::string plan_text(const fs::path& dir) {
  std::string ci = read_file(fs::path(CHANFRAC_SOURCE_DIR) / "data/plans/ci.toml");
  const auto replace = [&ci](const std::string& from, const std::string& to) {
    const auto at = ci.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, from);
    ci.replace(at, from.size(), to);
  };
  replace("name = \"ci\"", "name = \"ci-schema3\"\nmaterials = \"" + std::string(CHANFRAC_SOURCE_DIR) +
                               "/data/materials/paper.mat\"");
  replace("output = \"build/campaign-ci/ci.h5\"", "output = \"" + (dir / "v3.h5").string() + "\"");
  replace("store = \"build/campaign-ci/store\"", "store = \"" + (dir / "store").string() + "\"");
  replace("tau = [0.5, 1.0]", "tau = [0.1, 1.0]");
  return ci + "loading.stop_when_closed = true\n\n[conventional]\ntau = [1.0]\n";
}

/// The first value of `key` anywhere in the document.
const nlohmann::json* find_key(const nlohmann::json& j, const std::string& key) {
  if (j.is_object()) {
    if (j.contains(key)) return &j.at(key);
    for (const auto& [k, v] : j.items()) {
      if (const auto* f = find_key(v, key)) return f;
    }
  } else if (j.is_array()) {
    for (const auto& v : j) {
      if (const auto* f = find_key(v, key)) return f;
    }
  }
  return nullptr;
}

}  // namespace

TEST_CASE(
    "schema 3 end to end: campaign run -> closed, per-seed, conventional datasets = the store -> design") {
  const fs::path dir = testing::scratch("schema3-e2e");
  testing::write_file(dir / "v3.toml", plan_text(dir));
  const campaign::Plan plan = campaign::load_plan(dir / "v3.toml");
  const int rc =
      run_child({exe, "campaign", "run", (dir / "v3.toml").string(), "--jobs", "2"}, dir / "run.txt");
  const std::string out = read_file(dir / "run.txt");
  INFO(out);
  REQUIRE(rc == 0);
  CHECK(out.find("3 computed, 0 failed") != std::string::npos);

  const surrogate::Table t = surrogate::read_table(dir / "v3.h5");
  CHECK(t.provenance.schema_version == 3);
  REQUIRE(t.per_seed.count() == 1);
  REQUIRE(t.conventional.has_value());
  const campaign::Store store(plan.store);
  const double d_ave = plan.meshes[0].d_ave_m();
  std::size_t closed = 0, open = 0;
  for (const campaign::PointSpec& p : campaign::expand(plan)) {
    const campaign::Lookup l = store.lookup(p);
    REQUIRE(l.state == campaign::Lookup::State::ok);
    const campaign::PointResult& r = l.point.result;
    const std::size_t it = p.conventional() ? 0 : (p.tau < 0.5 ? 0 : 1);
    for (std::size_t k = 0; k < plan.stages_Pa.size(); ++k) {
      CAPTURE(p.key());
      CAPTURE(k);
      const bool recorded = k < r.stages.size();
      const bool shut = !recorded || r.stages[k].channel_aperture_m <= 0.1 * d_ave;
      const bool is_open = !shut && r.stages[k].converged;  // inside the model's domain at these stages
      if (p.conventional()) {
        const auto& c = *t.conventional;
        const std::size_t n = c.axes.index(0, 0, 0, it, k);
        CHECK(c.closed[n] == (shut ? 1 : 0));
        CHECK(c.valid[n] == (is_open ? 1 : 0));
        if (!is_open) continue;
        CHECK(c.seed_porosity[n] == r.stages[k].porosity);
        CHECK(c.seed_thickness[n] == r.stages[k].channel_aperture_m);
        CHECK(c.porosity[n] == r.stages[k].porosity);
        continue;
      }
      const std::size_t n = t.axes.index(0, 0, 0, it, k);
      CHECK(t.is_closed(n) == shut);
      CHECK(t.valid[n] == (is_open ? 1 : 0));
      closed += shut ? 1 : 0;
      open += is_open ? 1 : 0;
      const auto state = static_cast<surrogate::SeedCode>(t.per_seed.state[n]);
      CHECK(state == (shut ? surrogate::SeedCode::closed
                           : (is_open ? surrogate::SeedCode::open : surrogate::SeedCode::unsettled)));
      if (!is_open) {
        CHECK(std::isnan(t.per_seed.values[static_cast<int>(Field::porosity)][n]));
        continue;
      }
      CHECK(t.per_seed.values[static_cast<int>(Field::porosity)][n] == r.stages[k].porosity);
      CHECK(t.per_seed.values[static_cast<int>(Field::channel_aperture)][n] ==
            r.stages[k].channel_aperture_m);
      CHECK(t.per_seed.values[static_cast<int>(Field::pillar_height)][n] == r.stages[k].pillar_height_m);
      CHECK(t.per_seed.values[static_cast<int>(Field::initial_bonds)][n] == r.initial_bonds);
    }
  }
  CHECK(closed > 0);  // the τ 0.1 fracture closed within the stages
  CHECK(open > 0);

  // `chanfrac design` on a well at the table's node (20/40, 8 kg/m², 32 GPa, σ 30 MPa, pumped τ 1): the
  // conventional pack is the table's, K_conv = k_p(φ) w of the stored layer at σ 30 MPa.
  const std::string wells = read_file(fs::path(CHANFRAC_SOURCE_DIR) / "data/wells/shengli-a11.csv");
  testing::write_file(dir / "wells.csv",
                      wells.substr(0, wells.find("\nA11-X1") + 1) +
                          "V3-1,channel,3000,3050,20,1.4,1.4,30,10,0.1,0.1,2,2,40,,,20/40,32,0.28,8,5,6\n");
  const int drc = run_child({exe, "design", (dir / "wells.csv").string(), "--table", (dir / "v3.h5").string(),
                             "--format", "json", "--replicates", "0"},
                            dir / "design.json");
  const std::string doc = read_file(dir / "design.json");
  INFO(doc);
  REQUIRE(drc == 0);
  const nlohmann::json j = nlohmann::json::parse(doc);
  const auto* source = find_key(j, "conventional_source");
  REQUIRE(source != nullptr);
  CHECK(*source == "table");
  const auto& c = *t.conventional;
  const std::size_t n30 = c.axes.index(0, 0, 0, 0, 1);
  REQUIRE(c.valid[n30] == 1);
  const auto* phi = find_key(j, "conventional_porosity");
  REQUIRE(phi != nullptr);
  CHECK(phi->get<double>() == doctest::Approx(c.porosity[n30]).epsilon(1e-12));
  // K_conv with the sieve d_ave of 20/40 (0.63 mm), not the DEM grains' (the table's mesh axis): µm²·cm.
  const double K =
      model::conventional_conductivity(c.porosity[n30], c.thickness[n30], model::d_ave_m("20/40"));
  const auto* conv = find_key(j, "conventional");
  REQUIRE(conv != nullptr);
  CHECK(conv->at("K_um2_cm").get<double>() == doctest::Approx(K * 1e14).epsilon(1e-9));
}
