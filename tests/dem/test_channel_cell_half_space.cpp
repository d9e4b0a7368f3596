// Channel cell with the rock as an elastic half-space (ChannelCellSpec::rock_model = kHalfSpace): the
// nominal cell (no lattice), no rock particles, both faces carry σ l², the faces sag into the channel
// (aperture larger at the pillar, Fig. 9) by an amount ∝ 1/E. "ci" resolution. (The face coupling is
// serial; thread independence is the World's, tested in test_channel_cell.cpp.)
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "dem_engine/material_file.hpp"
#include "dem_engine/scenario_channel_cell.hpp"

using namespace chanfrac::dem;

namespace {

ChannelCellSpec half_space_spec(double modulus, int threads) {
  const auto set = load_materials(std::string(CHANFRAC_SOURCE_DIR) + "/data/materials/paper.mat");
  ChannelCellSpec s;
  s.rock = find_material(set, "rock");
  s.proppant = find_material(set, "proppant");
  s.tau = 0.75;
  s.rock_model = RockModel::kHalfSpace;
  s.half_space = {.modulus = modulus, .poisson = 0.25, .grid = 32, .update_interval = 10, .relaxation = 0.5};
  s.unbalanced_threshold = 1e-2;
  s.max_steps_per_stage = 20000;
  s.stages = {5e6, 10e6};
  s.pack_growth_stages = 6;
  s.pack_relax_ratio = 1e-2;
  s.pack_max_steps_per_stage = 5000;
  s.pack_max_final_steps = 20000;
  s.threads = threads;
  s.seed = 1;
  return s;
}

const ChannelCellResult& run32() {
  static const ChannelCellResult r = run_channel_cell(half_space_spec(32e9, 1));
  return r;
}

}  // namespace

TEST_CASE("half-space cell: nominal geometry, no rock particles, both faces carry sigma l^2") {
  const ChannelCellResult& r = run32();
  CHECK(r.rock_particles == 0);
  CHECK(r.rock_bonds == 0);
  CHECK(r.tau_actual == doctest::Approx(0.75).epsilon(1e-12));
  CHECK(r.cell_side == doctest::Approx(channel_cell_side_nominal(0.75, 5e-3)).epsilon(1e-15));
  CHECK(r.initial.channel_aperture == doctest::Approx(6e-3).epsilon(1e-12));  // flat faces h0 apart
  REQUIRE(r.stages.size() == 2);
  double previous = r.initial.channel_aperture;
  for (const ChannelCellStage& st : r.stages) {
    CAPTURE(st.target_stress);
    CHECK(st.converged);
    CHECK(std::abs(st.platen_stress - st.target_stress) < 0.005 * st.target_stress);
    CHECK(st.bottom_platen_stress == doctest::Approx(st.platen_stress).epsilon(0.01));
    CHECK(st.channel_aperture < previous);
    CHECK(st.pillar_aperture > st.channel_aperture);  // the faces sag into the channel
    CHECK(st.rock_tensile_failures + st.rock_shear_failures == 0);
    CHECK(st.porosity > 0.0);
    CHECK(st.porosity < 1.0);
    previous = st.channel_aperture;
  }
}

TEST_CASE("half-space cell at a fixed cell side: l as given, r from tau, the pillar packed to c") {
  ChannelCellSpec s = half_space_spec(32e9, 1);
  s.tau = 0.3;
  s.geometry = CellGeometry::kFixedSide;
  s.cell_side = 13.54e-3;
  s.stages = {5e6};
  const ChannelCellResult r = run_channel_cell(s);
  const double radius = 13.54e-3 * std::sqrt(0.3 / (std::numbers::pi * 1.3));  // r = l √(τ/(π(1+τ)))
  CHECK(r.cell_side == 13.54e-3);
  CHECK(r.pillar_radius == doctest::Approx(radius).epsilon(1e-15));
  CHECK(r.tau_actual == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(r.pack_solid_fraction == doctest::Approx(r.target_solid_fraction).epsilon(0.05));
  CHECK(r.initial.pillar_radius < radius);  // √(2⟨ρ²⟩) of the centres inside the mould of radius r
  CHECK(r.initial.pillar_radius > 0.8 * radius);
  REQUIRE(r.stages.size() == 1);
  CHECK(r.stages[0].converged);
}

TEST_CASE("half-space cell: the sag (pillar minus channel aperture) scales as 1/E") {
  const ChannelCellResult& stiff = run32();
  const ChannelCellResult soft = run_channel_cell(half_space_spec(16e9, 1));
  REQUIRE(soft.stages.size() == 2);
  const auto sag = [](const ChannelCellStage& s) { return s.pillar_aperture - s.channel_aperture; };
  CHECK(sag(soft.stages[1]) / sag(stiff.stages[1]) == doctest::Approx(2.0).epsilon(0.1));
}
