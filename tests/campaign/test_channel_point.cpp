// The adapter PointSpec → dem::ChannelCellSpec → PointResult (campaign/channel_point.hpp), the
// [[priority]] run order and the trimmed table: closed-form checks, no DEM run.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "campaign/assemble.hpp"
#include "campaign/channel_point.hpp"
#include "campaign/plan.hpp"
#include "campaign/runner.hpp"
#include "campaign_test_util.hpp"
#include "dem_engine/material_file.hpp"

using namespace chanfrac;
using namespace chanfrac::campaign;

namespace {

/// A table on `ax` whose every node is valid (values 1, 2 seeds): the trimmer tests punch holes in it.
surrogate::Table all_valid_table(const surrogate::Axes& ax) {
  surrogate::Table t = surrogate::Table::allocate(ax);
  for (std::size_t n = 0; n < ax.size(); ++n) {
    for (std::size_t f = 0; f < surrogate::field_count; ++f) t.values[f][n] = 1.0;
    t.valid[n] = 1;
    t.seeds[n] = 2;
  }
  return t;
}

const std::string ci_plan = std::string(CHANFRAC_SOURCE_DIR) + "/data/plans/ci.toml";

std::string error_of(const std::map<std::string, dem::ConfigValue>& res) {
  try {
    check_resolution(res, "p.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("every [resolution] key maps onto the channel-cell spec by name") {
  const Plan plan = load_plan(ci_plan);
  const auto set = dem::load_materials(plan.materials.string());
  const dem::Material rock = dem::find_material(set, "rock");
  const dem::Material prop = dem::find_material(set, "proppant");
  PointSpec p = expand(plan).front();
  p.resolution = {{"rock.E_per_Ec", 4.0},
                  {"cell.pillar_radius_mm", 4.5},
                  {"cell.pillar_height_mm", 5.5},
                  {"rock.radius_mm", 0.75},
                  {"rock.plate_layers", 4.0},
                  {"rock.fit_to_cell", true},
                  {"rock.backing", std::string("pressure")},
                  {"proppant.bond_gap_ratio", 0.05},
                  {"loading.damping", 0.2},
                  {"loading.servo_tolerance", 0.01},
                  {"loading.unbalanced_threshold", 2e-3},
                  {"loading.max_steps_per_stage", 1234.0},
                  {"loading.check_interval", 50.0},
                  {"loading.servo_relaxation", 0.3},
                  {"loading.platen_max_speed_m_s", 0.25},
                  {"loading.platen_max_travel_per_step", 4e-4},
                  {"loading.density_scaling", false},
                  {"loading.stop_when_closed", true},
                  {"loading.timestep_safety", 0.5},
                  {"threads", 2.0},
                  {"pack.growth_stages", 7.0},
                  {"pack.relax_ratio", 5e-3},
                  {"pack.max_steps_per_stage", 999.0},
                  {"pack.max_final_steps", 777.0},
                  {"cell.layout", std::string("uniform")},
                  {"rock.model", std::string("bonded-particles")},
                  {"rock.poisson_ratio", 0.3},
                  {"rock.face_grid", 48.0},
                  {"rock.face_update_interval", 5.0},
                  {"rock.face_relaxation", 0.7}};
  // The test covers every key a campaign may set, except the fixed-side geometry's (its own test below)
  // and the uniform layer's mass (the layout's cross-key rule; dem/test_channel_cell_config.cpp).
  std::size_t campaign_keys = 0;
  for (const dem::CellKey& k : dem::channel_cell_keys()) {
    campaign_keys += k.scope == dem::CellKeyScope::any && k.name != "cell.geometry" &&
                     k.name != "cell.side_mm" && k.name != "proppant.areal_mass_kg_m2";
  }
  CHECK(p.resolution.size() == campaign_keys);
  const dem::ChannelCellSpec s = channel_cell_spec(p, rock, prop, "p.toml");
  CHECK(s.pillar_radius == doctest::Approx(4.5e-3));
  CHECK(s.pillar_height == doctest::Approx(5.5e-3));
  CHECK(s.rock_radius == doctest::Approx(0.75e-3));
  CHECK(s.plate_layers == 4);
  CHECK(s.fit_rock_to_cell);
  CHECK(s.backing == dem::PlateBacking::kPressure);
  CHECK(s.bond_gap_ratio == 0.05);
  CHECK(s.damping == 0.2);
  CHECK(s.servo_tolerance == 0.01);
  CHECK(s.unbalanced_threshold == 2e-3);
  CHECK(s.max_steps_per_stage == 1234);
  CHECK(s.check_interval == 50);
  CHECK(s.servo_relaxation == 0.3);
  CHECK(s.platen_max_speed == 0.25);
  CHECK(s.platen_max_travel == 4e-4);
  CHECK_FALSE(s.density_scaling);
  CHECK(s.stop_when_closed);
  CHECK(s.timestep_safety == 0.5);
  CHECK(s.threads == 2);
  CHECK(s.pack_growth_stages == 7);
  CHECK(s.pack_relax_ratio == 5e-3);
  CHECK(s.pack_max_steps_per_stage == 999);
  CHECK(s.pack_max_final_steps == 777);
  CHECK(s.layout == dem::CellLayout::kUniform);
  CHECK(s.rock_model == dem::RockModel::kBondedParticles);
  CHECK(s.half_space.poisson == 0.3);
  CHECK(s.half_space.grid == 48);
  CHECK(s.half_space.update_interval == 5);
  CHECK(s.half_space.relaxation == 0.7);
  // The point's own coordinates: mesh radii are half the diameters, E_c = E / (E/E_c).
  CHECK(s.proppant_r_min == doctest::Approx(0.5 * p.d_min_m));
  CHECK(s.proppant_r_max == doctest::Approx(0.5 * p.d_max_m));
  CHECK(s.concentration == p.concentration_kg_m2);
  CHECK(s.tau == p.tau);
  CHECK(s.seed == p.seed);
  CHECK(s.stages == p.stages_Pa);
  CHECK(s.rock_contact_modulus == doctest::Approx(32e9 / 4.0));
  CHECK(s.rock.name == "rock");
  CHECK(s.proppant.name == "proppant");
  dem::validate(s);
}

TEST_CASE("rock.model = half-space: the point's E is the half-space modulus, E_per_Ec not needed") {
  const Plan plan = load_plan(ci_plan);
  const auto set = dem::load_materials(plan.materials.string());
  PointSpec p = expand(plan).front();
  p.resolution = {{"rock.model", std::string("half-space")}, {"rock.face_grid", 32.0}};
  const dem::ChannelCellSpec s =
      channel_cell_spec(p, dem::find_material(set, "rock"), dem::find_material(set, "proppant"), "p.toml");
  CHECK(s.rock_model == dem::RockModel::kHalfSpace);
  CHECK(s.half_space.modulus == p.modulus_Pa);
  CHECK(s.half_space.grid == 32);
  CHECK(s.rock_contact_modulus == 0.0);
  CHECK(error_of({{"rock.model", std::string("bonded-particles")}}).find("E_per_Ec") != std::string::npos);
  CHECK(error_of({{"rock.model", std::string("soft")}}).find("allowed: bonded-particles, half-space") !=
        std::string::npos);
  CHECK(error_of({{"rock.E_per_Ec", 3.9}, {"rock.face_grid", 33.0}}).find("even") != std::string::npos);
  dem::validate(s);
}

TEST_CASE("a plan's cell.geometry = fixed-side: the cell side is fixed, the pillar radius follows from tau") {
  const Plan plan = load_plan(ci_plan);
  const auto set = dem::load_materials(plan.materials.string());
  PointSpec p = expand(plan).front();
  p.resolution = {{"rock.model", std::string("half-space")},
                  {"cell.geometry", std::string("fixed-side")},
                  {"cell.side_mm", 13.54}};
  const dem::ChannelCellSpec s =
      channel_cell_spec(p, dem::find_material(set, "rock"), dem::find_material(set, "proppant"), "p.toml");
  CHECK(s.geometry == dem::CellGeometry::kFixedSide);
  CHECK(s.cell_side == 13.54e-3);
  CHECK(dem::channel_cell_nominal(s).pillar_radius ==
        doctest::Approx(13.54e-3 * std::sqrt(p.tau / (std::numbers::pi * (1.0 + p.tau)))).epsilon(1e-15));
  dem::validate(s);
  // Cross-key rules are the plan's too, before any point runs.
  CHECK(error_of({{"rock.E_per_Ec", 3.9}, {"cell.geometry", std::string("fixed-side")}}) ==
        "p.toml: resolution: cell.geometry = \"fixed-side\" needs cell.side_mm (the cell side l; the pillar "
        "radius is l sqrt(tau/(pi(1+tau))))");
  CHECK(error_of({{"rock.model", std::string("half-space")}, {"rock.radius_mm", 0.5}})
            .find("p.toml: resolution: rock.radius_mm is a bonded-particles key") == 0);
  const std::string text =
      "name = \"x\"\noutput = \"x.h5\"\nstore = \"x\"\nrock_model = \"r\"\ngeometry = \"g\"\n"
      "[axes]\nmesh = [\"40/70\"]\nconcentration_kg_m2 = [8]\nmodulus_GPa = [32]\n"
      "tau = [0.75]\nstress_MPa = [5]\nseeds = 1\n[resolution.rock]\nmodel = \"half-space\"\n"
      "plate_layers = 3\n";
  std::string plan_error;
  try {
    (void)parse_plan(text, "h.toml");
  } catch (const std::invalid_argument& e) {
    plan_error = e.what();
  }
  CHECK(plan_error.starts_with("h.toml:"));
  CHECK(plan_error.find(": resolution: rock.plate_layers is a bonded-particles key") != std::string::npos);
}

TEST_CASE("resolution errors name the plan file and the key") {
  CHECK(error_of({{"rock.E_per_Ec", 3.9}}).empty());
  const std::string unknown = error_of({{"rock.E_per_Ec", 3.9}, {"rock.radius_m", 1e-3}});
  CHECK(unknown.find("p.toml: resolution.rock.radius_m is not a known key") == 0);
  CHECK(unknown.find("rock.radius_mm") != std::string::npos);  // lists the known keys
  CHECK(
      error_of({{"loading.damping", 0.7}}).find("p.toml: required key resolution.rock.E_per_Ec is missing") ==
      0);
  CHECK(error_of({{"rock.E_per_Ec", 3.9}, {"rock.plate_layers", 2.5}})
            .find("resolution.rock.plate_layers = 2.5") != std::string::npos);
  CHECK(error_of({{"rock.E_per_Ec", -1.0}}).find("outside the allowed range (0, 1000]") != std::string::npos);
  CHECK(error_of({{"rock.E_per_Ec", 3.9}, {"rock.fit_to_cell", 1.0}}).find("must be true or false") !=
        std::string::npos);
  // Old plan names are refused with the new name; axis keys are the plan's, not the resolution's.
  CHECK(error_of({{"rock.E_per_Ec", 3.9}, {"rock_radius_mm", 0.5}}) ==
        "p.toml: resolution.rock_radius_mm was renamed: use rock.radius_mm");
  CHECK(error_of({{"E_per_Ec", 3.9}}) == "p.toml: resolution.E_per_Ec was renamed: use rock.E_per_Ec");
  CHECK(error_of({{"rock.E_per_Ec", 3.9}, {"cell.tau", 0.5}}).find("is set by axes.tau") !=
        std::string::npos);
  // The runner factory checks the plan before any point runs.
  Plan plan = load_plan(ci_plan);
  plan.resolution["mystery"] = 1.0;
  CHECK_THROWS_WITH_AS((void)channel_cell_runner(plan), doctest::Contains("resolution.mystery"),
                       std::invalid_argument);
}

TEST_CASE("stage measurements map onto stage records") {
  dem::ChannelCellResult r;
  r.tau_actual = 0.75;
  r.initial_bonds = 321;
  r.wall_seconds = 2.5;
  dem::ChannelCellStage st;
  st.target_stress = 10e6;
  st.porosity = 0.31;
  st.channel_aperture = 3e-3;
  st.pillar_aperture = 3.1e-3;
  st.pillar_height = 3.2e-3;
  st.pillar_radius = 5.1e-3;
  st.tensile_failures = 4;
  st.shear_failures = 5;
  st.rock_tensile_failures = 99;  // rock bonds are not the pillar's
  st.unbalanced_ratio = 1e-3;
  st.steps = 1000;
  st.converged = true;
  r.stages = {st};
  const PointResult p = point_result(r);
  REQUIRE(p.stages.size() == 1);
  CHECK(p.tau_actual == 0.75);
  CHECK(p.initial_bonds == 321);
  CHECK(p.wall_seconds == 2.5);
  const StageRecord& s = p.stages[0];
  CHECK(s.stress_Pa == 10e6);
  CHECK(s.porosity == 0.31);
  CHECK(s.channel_aperture_m == 3e-3);
  CHECK(s.pillar_aperture_m == 3.1e-3);
  CHECK(s.pillar_height_m == 3.2e-3);
  CHECK(s.pillar_radius_m == 5.1e-3);
  CHECK(s.tensile_failures == 4);
  CHECK(s.shear_failures == 5);
  CHECK(s.unbalanced_ratio == 1e-3);
  CHECK(s.steps == 1000);
  CHECK(s.converged);
}

TEST_CASE("[[priority]] runs the listed points first without changing the table order") {
  const auto dir = testing::scratch("priority");
  const std::string text =
      testing::small_plan(dir) +
      "[[priority]]\nmesh = [\"20/40\"]\nmodulus_GPa = [32]\n[[priority]]\ntau = [1.2]\n";
  const Plan plan = parse_plan(text, "prio.toml");
  REQUIRE(plan.priority.size() == 2);
  const Pending p = pending_points(plan, Store(plan.store), false);
  REQUIRE(p.todo.size() == 24);
  for (std::size_t i = 0; i < 6; ++i) {  // 3 tau x 2 seeds of 20/40 at 32 GPa first
    CHECK(p.todo[i].mesh == "20/40");
    CHECK(p.todo[i].modulus_Pa == 32e9);
  }
  for (std::size_t i = 6; i < 12; ++i) CHECK(p.todo[i].tau == 1.2);  // then the other tau = 1.2 points
  CHECK(p.todo[12].key() == "m40-70_c8_E24_t0.3_s1");                // then table order
  CHECK(expand(plan).front().key() == "m40-70_c8_E24_t0.3_s1");
  // Values must lie on the axes.
  CHECK_THROWS_WITH_AS(
      parse_plan(testing::small_plan(dir) + "[[priority]]\nmodulus_GPa = [33]\n", "prio.toml"),
      doctest::Contains("priority[0].modulus_GPa[0] = 33 is not a value of the corresponding axis"),
      std::invalid_argument);
}

TEST_CASE("the trimmed table is a fully valid sub-grid, dropping the value with the most holes") {
  surrogate::Axes ax;
  ax.mesh = {{"40/70", 0.42e-3, 0.84e-3, 0.63e-3}, {"20/40", 0.84e-3, 1.68e-3, 1.26e-3}};
  ax.concentration_kg_m2 = {6, 8};
  ax.modulus_Pa = {24e9, 32e9, 40e9};
  ax.tau = {0.1, 0.5, 0.75, 1.0};
  ax.stress_Pa = {10e6, 20e6, 30e6};
  surrogate::Table t = surrogate::Table::allocate(ax);
  // Valid: 20/40, c 8, E 32 and 40, every tau, stresses 10 and 20 MPa; then holes: tau 0.1 is crushed
  // at 20 MPa for both E (its slice is half invalid), one interior node (E 40, tau 0.75, 10 MPa) failed.
  for (std::size_t e = 1; e < 3; ++e)
    for (std::size_t it = 0; it < 4; ++it)
      for (std::size_t is = 0; is < 2; ++is) {
        const std::size_t n = ax.index(1, 1, e, it, is);
        for (std::size_t f = 0; f < surrogate::field_count; ++f)
          t.values[f][n] =
              100.0 * static_cast<double>(e) + 10.0 * static_cast<double>(it) + static_cast<double>(is);
        t.valid[n] = 1;
        t.seeds[n] = 2;
      }
  t.valid[ax.index(1, 1, 1, 0, 1)] = t.valid[ax.index(1, 1, 2, 0, 1)] = 0;
  t.valid[ax.index(1, 1, 2, 2, 0)] = 0;
  const surrogate::Table r = trim_to_valid(t);
  REQUIRE(r.axes.mesh.size() == 1);
  CHECK(r.axes.mesh[0].label == "20/40");
  CHECK(r.axes.concentration_kg_m2 == std::vector<double>{8});
  CHECK(r.axes.modulus_Pa == std::vector<double>{32e9, 40e9});
  // tau 0.1 (share 2/4) goes first; then the interior tau 0.75 (share 1/4, tied with E 40 and 10 MPa,
  // which are edges): the ranges of E and sigma survive.
  CHECK(r.axes.tau == std::vector<double>{0.5, 1.0});
  CHECK(r.axes.stress_Pa == std::vector<double>{10e6, 20e6});
  for (unsigned char v : r.valid) CHECK(v == 1);
  CHECK(r.at(surrogate::Field::porosity, r.axes.index(0, 0, 1, 1, 0)) == 230.0);  // E 40, tau 1.0, 10 MPa
  CHECK(r.provenance.plan_text.find(
            "dropped: mesh 40/70; concentration_kg_m2 6; modulus_GPa 24; tau 0.1; tau 0.75; "
            "stress_MPa 30") != std::string::npos);
  surrogate::Table none = surrogate::Table::allocate(ax);
  CHECK_THROWS_AS((void)trim_to_valid(none), std::runtime_error);
}

TEST_CASE(
    "with a core (the first [[priority]]) the trimmed table keeps the core's slice, grown where it can") {
  surrogate::Axes ax;
  ax.mesh = {{"30/50", 0.6e-3, 1.2e-3, 0.9e-3}, {"20/40", 0.84e-3, 1.68e-3, 1.26e-3}};
  ax.concentration_kg_m2 = {6, 8, 10};
  ax.modulus_Pa = {32e9, 40e9};
  ax.tau = {0.5, 1.0};
  ax.stress_Pa = {10e6, 20e6};
  surrogate::Table t = surrogate::Table::allocate(ax);
  const auto set_valid = [&](std::size_t m, std::size_t c, std::size_t e) {
    for (std::size_t it = 0; it < 2; ++it)
      for (std::size_t is = 0; is < 2; ++is) {
        const std::size_t n = ax.index(m, c, e, it, is);
        for (std::size_t f = 0; f < surrogate::field_count; ++f) t.values[f][n] = 1.0;
        t.valid[n] = 1;
        t.seeds[n] = 2;
      }
  };
  // The campaign ran 30/50 at 8 kg/m2 for both E (the core), then 20/40 at every c for 32 GPa: the
  // 20/40 slice is larger (12 vs 8 nodes), but the core decides.
  set_valid(0, 1, 0);
  set_valid(0, 1, 1);
  for (std::size_t c = 0; c < 3; ++c) set_valid(1, c, 0);
  CHECK(trim_to_valid(t).axes.mesh[0].label == "20/40");  // without a core: the greedy box
  Plan::Priority core;
  core.mesh = {"30/50"};
  core.concentration_kg_m2 = {8};
  core.modulus_Pa = {32e9, 40e9};
  const surrogate::Table r = trim_to_valid(t, &core);
  REQUIRE(r.axes.mesh.size() == 1);
  CHECK(r.axes.mesh[0].label == "30/50");
  CHECK(r.axes.concentration_kg_m2 == std::vector<double>{8});
  CHECK(r.axes.modulus_Pa == std::vector<double>{32e9, 40e9});
  // Adding 20/40 at E 40 GPa is not possible (not run); once it is, the mesh axis grows.
  set_valid(1, 1, 1);
  const surrogate::Table g = trim_to_valid(t, &core);
  CHECK(g.axes.mesh.size() == 2);
  CHECK(g.axes.concentration_kg_m2 == std::vector<double>{8});
  for (unsigned char v : g.valid) CHECK(v == 1);
}

TEST_CASE("with a core, an edge value is exchanged for a larger slice: sigma 60 against a whole mesh") {
  surrogate::Axes ax;
  ax.mesh = {{"30/50", 0.6e-3, 1.2e-3, 0.9e-3}, {"20/40", 0.84e-3, 1.68e-3, 1.26e-3}};
  ax.concentration_kg_m2 = {8};
  ax.modulus_Pa = {32e9};
  ax.tau = {0.3, 0.5, 1.0};
  ax.stress_Pa = {10e6, 20e6, 30e6, 40e6, 50e6, 60e6};
  surrogate::Table t = all_valid_table(ax);
  // One 20/40 node did not converge at the top stage (as m20-40_c8_E32_t0.3_s2 at 60 MPa).
  t.valid[ax.index(1, 0, 0, 0, 5)] = 0;
  Plan::Priority core;
  core.mesh = {"30/50"};
  core.tau = {0.3, 0.5, 1.0};
  const surrogate::Table r = trim_to_valid(t, &core);
  // Grow alone cannot add 20/40 (18 nodes, one invalid); dropping the edge sigma 60 (3 nodes of the
  // core) to add the mesh gives 30 nodes instead of 18.
  CHECK(r.axes.mesh.size() == 2);
  CHECK(r.axes.tau.size() == 3);  // the core's tau are never traded
  CHECK(r.axes.stress_Pa == std::vector<double>{10e6, 20e6, 30e6, 40e6, 50e6});
  for (unsigned char v : r.valid) CHECK(v == 1);
  // An interior hole is never traded (no gaps inside an axis): the mesh stays out.
  surrogate::Table h = t;
  h.valid[ax.index(1, 0, 0, 0, 5)] = 1;
  h.valid[ax.index(1, 0, 0, 0, 2)] = 0;  // 20/40, tau 0.3, 30 MPa
  const surrogate::Table rh = trim_to_valid(h, &core);
  CHECK(rh.axes.mesh.size() == 1);
  CHECK(rh.axes.stress_Pa.size() == 6);
}

TEST_CASE("with a core, the exchange trades at most the end values of the stress axis") {
  surrogate::Axes ax;
  ax.mesh = {{"30/50", 0.6e-3, 1.2e-3, 0.9e-3}, {"20/40", 0.84e-3, 1.68e-3, 1.26e-3}};
  ax.concentration_kg_m2 = {8};
  ax.modulus_Pa = {32e9};
  ax.tau = {0.3, 0.5, 1.0};
  ax.stress_Pa = {10e6, 20e6, 30e6, 40e6, 50e6, 60e6, 70e6, 80e6};
  surrogate::Table t = all_valid_table(ax);
  // 20/40 at tau 0.3 closes from 70 MPa: adding the mesh would pay (2 x 3 x 6 = 36 nodes > 1 x 3 x 8)
  // but needs sigma 70 and 80 traded; only the end value 80 may go, so the core's stress range stays.
  t.valid[ax.index(1, 0, 0, 0, 6)] = t.valid[ax.index(1, 0, 0, 0, 7)] = 0;
  Plan::Priority core;
  core.mesh = {"30/50"};
  core.tau = {0.3, 0.5, 1.0};
  const surrogate::Table r = trim_to_valid(t, &core);
  CHECK(r.axes.mesh.size() == 1);
  CHECK(r.axes.stress_Pa.size() == 8);
  // Closing only at 80 MPa: the end value is traded and the mesh comes in.
  t.valid[ax.index(1, 0, 0, 0, 6)] = 1;
  const surrogate::Table r2 = trim_to_valid(t, &core);
  CHECK(r2.axes.mesh.size() == 2);
  CHECK(r2.axes.stress_Pa.size() == 7);
}
