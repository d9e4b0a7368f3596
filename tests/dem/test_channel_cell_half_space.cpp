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

TEST_CASE("uniform layer (conventional reference): mass per area and height by closed form") {
  ChannelCellSpec s = half_space_spec(32e9, 1);
  s.layout = CellLayout::kUniform;
  // m = c τ/(1 + τ), h = m h0 / c = h0 τ/(1 + τ): at c 8, τ 0.75, h0 6 mm: 24/7 kg/m², 18/7 mm.
  CHECK(uniform_layer_areal_mass(s) == doctest::Approx(24.0 / 7.0).epsilon(1e-15));
  CHECK(uniform_layer_height(s) == doctest::Approx(18e-3 / 7.0).epsilon(1e-15));
  ChannelCellSpec given = s;
  given.layer_areal_mass = 4.0;  // a given areal mass: h = 4 · 6 mm / 8
  CHECK(uniform_layer_areal_mass(given) == 4.0);
  CHECK(uniform_layer_height(given) == doctest::Approx(3e-3).epsilon(1e-15));
  given.layer_areal_mass = 1.0;  // 0.75 mm: thinner than a 20/40 grain (1.68 mm)
  CHECK_THROWS_WITH_AS(validate(given), doctest::Contains("uniform layer height"), std::invalid_argument);
  s.stages = {5e6};
  const ChannelCellResult r = run_channel_cell(s);
  CHECK(r.cell_side == doctest::Approx(channel_cell_side_nominal(0.75, 5e-3)).epsilon(1e-15));
  CHECK(r.pillar_radius == 0.0);
  CHECK(r.tau_actual == 0.75);
  // The pack meets its solid fraction to round-off, so the mass per area is m and the gap h.
  CHECK(r.areal_mass == doctest::Approx(24.0 / 7.0).epsilon(1e-9));
  CHECK(r.initial_gap == doctest::Approx(18e-3 / 7.0).epsilon(1e-15));
  CHECK(r.initial.channel_aperture == doctest::Approx(18e-3 / 7.0).epsilon(1e-12));  // flat faces
  // The same proppant as the pillar cell at this τ: as many grains within one.
  const ChannelCellResult& pillar = run32();
  CHECK(
      std::abs(static_cast<double>(r.proppant_particles) - static_cast<double>(pillar.proppant_particles)) <=
      1.0 + 0.02 * static_cast<double>(pillar.proppant_particles));
  REQUIRE(r.stages.size() == 1);
  const ChannelCellStage& st = r.stages[0];
  CHECK(st.converged);
  CHECK(st.porosity > 0.3);  // a random pack of the layer's grains, squeezed at 5 MPa
  CHECK(st.porosity < 0.6);
  CHECK(st.channel_aperture < r.initial.channel_aperture);
  CHECK(st.channel_aperture > 0.5 * r.initial.channel_aperture);
  // No pillar, no sag: the gap at the axis and on the boundary lines agree within a grain.
  CHECK(std::abs(st.pillar_aperture - st.channel_aperture) < 2.0 * s.proppant_r_max);
}

TEST_CASE("stop_when_closed: the loading ends at the first stage whose channel closes (w_f <= 0.1 d_ave)") {
  const double pi = std::numbers::pi;
  CHECK(channel_closed(0.1e-3, 1.1e-3));
  CHECK_FALSE(channel_closed(0.12e-3, 1.1e-3));
  CHECK(kClosedApertureFraction == 0.1);
  ChannelCellSpec s = half_space_spec(10e9, 1);  // soft rock, small tau: the channel closes early
  s.tau = 0.1;
  s.geometry = CellGeometry::kFixedSide;
  s.cell_side = 13.54e-3;
  s.stages = {10e6, 20e6, 30e6, 40e6, 50e6, 60e6};
  const ChannelCellResult all = run_channel_cell(s);
  s.stop_when_closed = true;
  const ChannelCellResult stop = run_channel_cell(s);
  const double d_ave = s.proppant_r_min + s.proppant_r_max;
  std::size_t first_closed = all.stages.size();  // the first stage of the full run whose channel closed
  for (std::size_t k = 0; k < all.stages.size() && first_closed == all.stages.size(); ++k) {
    if (channel_closed(all.stages[k].channel_aperture, d_ave)) first_closed = k;
  }
  CAPTURE(first_closed);
  CAPTURE(all.closed_at_stress);
  REQUIRE(stop.closed_at_stress > 0.0);
  CHECK(stop.stages.size() == first_closed);  // the same run up to there (same seed), then it stops
  for (const ChannelCellStage& st : stop.stages) CHECK_FALSE(channel_closed(st.channel_aperture, d_ave));
  for (std::size_t k = 0; k < stop.stages.size(); ++k)
    CHECK(stop.stages[k].channel_aperture == all.stages[k].channel_aperture);
  CHECK(stop.closed_at_stress == s.stages[first_closed]);
  CHECK(13.54e-3 * std::sqrt(0.1 / (pi * 1.1)) == doctest::Approx(stop.pillar_radius).epsilon(1e-15));
}

TEST_CASE("half-space cell: the sag (pillar minus channel aperture) scales as 1/E") {
  const ChannelCellResult& stiff = run32();
  const ChannelCellResult soft = run_channel_cell(half_space_spec(16e9, 1));
  REQUIRE(soft.stages.size() == 2);
  const auto sag = [](const ChannelCellStage& s) { return s.pillar_aperture - s.channel_aperture; };
  CHECK(sag(soft.stages[1]) / sag(stiff.stages[1]) == doctest::Approx(2.0).epsilon(0.1));
}

TEST_CASE("half-space cell: the platen speed limit per step over the mean radius, the contact overlaps") {
  const ChannelCellResult& ref = run32();
  CHECK(ref.platen_speed_limit == 0.5);  // platen_max_speed, the default
  // The same travel per step as 0.5 m/s at this Δt: the same limit, so the same run.
  ChannelCellSpec s = half_space_spec(32e9, 1);
  const double mean_radius = 0.5 * (s.proppant_r_min + s.proppant_r_max);
  s.platen_max_travel = 0.5 * ref.timestep / mean_radius;
  s.platen_max_speed = 123.0;  // ignored when the travel is set
  CHECK(platen_speed_limit(s, ref.timestep) == doctest::Approx(0.5).epsilon(1e-14));
  CHECK(platen_speed_limit(s, 0.5 * ref.timestep) == doctest::Approx(1.0).epsilon(1e-14));
  const ChannelCellResult r = run_channel_cell(s);
  CHECK(r.platen_speed_limit == doctest::Approx(0.5).epsilon(1e-14));
  REQUIRE(r.stages.size() == ref.stages.size());
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    CAPTURE(k);
    CHECK(r.stages[k].channel_aperture == doctest::Approx(ref.stages[k].channel_aperture).epsilon(1e-6));
    // P99 of overlap / (R_A + R_B): positive, small for these soft grains at 5-10 MPa, growing with σ.
    CHECK(r.stages[k].overlap_p99 > 0.0);
    CHECK(r.stages[k].overlap_p99 < 0.5);
  }
  CHECK(ref.stages[1].overlap_p99 > ref.stages[0].overlap_p99);
  s.platen_max_travel = 1.0;
  CHECK_THROWS_AS(validate(s), std::invalid_argument);
}
