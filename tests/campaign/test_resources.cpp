// dem_engine/resource_estimate.hpp against its closed forms, and the refusals it exists for.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dem_engine/cell_geometry.hpp"
#include "dem_engine/resource_estimate.hpp"
#include "dem_engine/specimen.hpp"

using namespace chanfrac::dem;

namespace {

ChannelCellSpec base_spec() {
  ChannelCellSpec s;
  s.tau = 0.75;
  s.pillar_radius = 5e-3;
  s.pillar_height = 6e-3;
  s.rock_radius = 0.5e-3;
  s.plate_layers = 3;
  s.proppant.density = 2650.0;
  s.proppant_r_min = s.proppant_r_max = 0.3e-3;  // one size: E[r^3] = r^3
  s.concentration = 8.0;
  s.stages = {10e6, 20e6};
  return s;
}

std::string refusal(const ChannelCellSpec& s, const ResourceLimits& limits = {}) {
  try {
    check_resources(s, limits, "--max-memory-GB");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("the estimate is the closed form of its header") {
  const ChannelCellSpec s = base_spec();
  const ResourceEstimate e = estimate_channel_cell(s);
  const double l = channel_cell_side_nominal(0.75, 5e-3);
  // τ = π r² / (l² − π r²)  ⇒  l = r √(π (1 + τ) / τ)
  CHECK(l == doctest::Approx(5e-3 * std::sqrt(std::numbers::pi * 1.75 / 0.75)));
  const double a = 4.0 * 0.5e-3 / std::sqrt(3.0);
  CHECK(bcc_lattice_constant(0.5e-3) == doctest::Approx(a));
  CHECK(e.rock_particles == doctest::Approx(2.0 * 3.0 * (l / a) * (l / a)));
  const double grain = 2650.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.3e-3, 3);
  CHECK(e.proppant_particles == doctest::Approx(8.0 * std::numbers::pi * 25e-6 / grain));
  CHECK(e.memory_bytes ==
        doctest::Approx(bytes_per_particle * e.particles() + bytes_per_grid_cell * e.grid_cells));
  // Uniform radii in [r0, r1]: E[r^3] = (r1^4 - r0^4) / (4 (r1 - r0)).
  ChannelCellSpec u = s;
  u.proppant_r_min = 0.2e-3;
  u.proppant_r_max = 0.4e-3;
  const double mean_r3 = (std::pow(0.4e-3, 4) - std::pow(0.2e-3, 4)) / (4.0 * 0.2e-3);
  CHECK(estimate_channel_cell(u).proppant_particles ==
        doctest::Approx(8.0 * std::numbers::pi * 25e-6 / (2650.0 * 4.0 / 3.0 * std::numbers::pi * mean_r3)));
  CHECK(refusal(s).empty());  // an ordinary cell: a few MB
  CHECK(e.memory_bytes < 1e8);
}

TEST_CASE("a fixed-side cell is estimated on its side and the pillar radius that follows from tau") {
  ChannelCellSpec s = base_spec();
  s.geometry = CellGeometry::kFixedSide;
  s.cell_side = 12e-3;
  const ResourceEstimate e = estimate_channel_cell(s);
  CHECK(e.cell_side_m == 12e-3);
  const double r = pillar_radius_from_side(0.75, 12e-3);
  const double grain = 2650.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.3e-3, 3);
  CHECK(e.proppant_particles == doctest::Approx(8.0 * std::numbers::pi * r * r / grain));
}

TEST_CASE("the half-space rock has no rock spheres but two face grids") {
  ChannelCellSpec s = base_spec();
  s.rock_model = RockModel::kHalfSpace;
  s.half_space.grid = 64;
  const ResourceEstimate e = estimate_channel_cell(s);
  CHECK(e.rock_particles == 0.0);
  CHECK(e.face_nodes == 2.0 * 64.0 * 64.0);
  const double l = channel_cell_side_nominal(0.75, 5e-3);
  const double cell = 2.0 * 0.3e-3;  // no plates: the grid spans the pillar height only
  CHECK(e.grid_cells == doctest::Approx(l * l * 6e-3 / (cell * cell * cell)));
  CHECK(e.memory_bytes ==
        doctest::Approx(bytes_per_particle * e.proppant_particles + bytes_per_grid_cell * e.grid_cells +
                        bytes_per_face_node * e.face_nodes));
  CHECK(refusal(s).empty());
  s.half_space.grid = 4096;  // the largest grid the key allows: ~4 GiB of faces, under the default limit
  CHECK(refusal(s).empty());
  CHECK(refusal(s, {.max_memory_bytes = 1e9}).find("rock-face nodes") != std::string::npos);
}

TEST_CASE("inputs off by orders of magnitude are refused with the estimate and how to raise the limit") {
  ChannelCellSpec rock = base_spec();
  rock.rock_radius = 1e-7;  // 1e-4 mm
  ChannelCellSpec pillar = base_spec();
  pillar.pillar_radius = 1.0;
  pillar.pillar_height = 1.0;
  ChannelCellSpec grains = base_spec();
  grains.proppant_r_min = grains.proppant_r_max = 0.5e-6;  // 0.001 mm diameter
  ChannelCellSpec tau = base_spec();
  tau.tau = 1e-300;
  ChannelCellSpec side = base_spec();  // fixed-side geometry: the side, not the pillar radius, is given
  side.geometry = CellGeometry::kFixedSide;
  side.cell_side = 1.0;
  for (const ChannelCellSpec* s : {&rock, &pillar, &grains, &tau, &side}) {
    const std::string msg = refusal(*s);
    INFO(msg);
    CHECK(msg.find("GiB") != std::string::npos);
    CHECK(msg.find("--max-memory-GB") != std::string::npos);
  }
  ChannelCellSpec stages = base_spec();
  stages.stages.clear();
  for (int i = 1; i <= 20001; ++i) stages.stages.push_back(1e-3 * i);  // 1e-9 MPa steps
  CHECK(refusal(stages).find("20001 closure-stress stages") != std::string::npos);
  // Raising the limit lets a large (but finite) cell through.
  CHECK_FALSE(refusal(grains).empty());
  CHECK(refusal(grains, {.max_memory_bytes = 1e30, .max_stages = 10000}).empty());
}
