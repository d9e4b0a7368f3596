// Resource estimate of a channel cell before it is built (resource_estimate.hpp).
#include "dem_engine/resource_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "dem_engine/specimen.hpp"

namespace chanfrac::dem {
namespace {

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

ResourceEstimate estimate_channel_cell(const ChannelCellSpec& s) {
  ResourceEstimate e;
  e.stages = s.stages.size();
  const NominalCell cell = channel_cell_nominal(s);  // fixed pillar radius or fixed side
  e.cell_side_m = cell.side;
  if (!(s.rock_radius > 0.0)) throw std::invalid_argument("channel cell: rock_radius must be > 0 m");
  if (!(s.proppant_r_min > 0.0 && s.proppant_r_max >= s.proppant_r_min))
    throw std::invalid_argument("channel cell: proppant radii must satisfy 0 < r_min <= r_max");
  const bool half_space = s.rock_model == RockModel::kHalfSpace;
  const double a = bcc_lattice_constant(s.rock_radius);
  const double per_side = e.cell_side_m / a;
  if (half_space) {  // no rock spheres: two face grids
    const double n = static_cast<double>(s.half_space.grid);
    e.face_nodes = 2.0 * n * n;
  } else {
    e.rock_particles = 2.0 * static_cast<double>(std::max(s.plate_layers, 1)) * per_side * per_side;
  }
  const double r0 = s.proppant_r_min, r1 = s.proppant_r_max;
  const double mean_r3 = r1 > r0 ? (r1 * r1 * r1 * r1 - r0 * r0 * r0 * r0) / (4.0 * (r1 - r0)) : r0 * r0 * r0;
  const double grain_mass = s.proppant.density * 4.0 / 3.0 * std::numbers::pi * mean_r3;
  const double pillar_mass = s.concentration * std::numbers::pi * cell.pillar_radius * cell.pillar_radius;
  e.proppant_particles = grain_mass > 0.0 ? pillar_mass / grain_mass : 0.0;
  const double plate =
      half_space ? 0.0 : 2.0 * s.rock_radius + 0.5 * a * static_cast<double>(std::max(s.plate_layers - 1, 0));
  const double grid = 2.0 * (half_space ? r1 : std::max(r1, s.rock_radius));
  e.grid_cells = e.cell_side_m * e.cell_side_m * (s.pillar_height + 2.0 * plate) / (grid * grid * grid);
  e.memory_bytes = bytes_per_particle * e.particles() + bytes_per_grid_cell * e.grid_cells +
                   bytes_per_face_node * e.face_nodes;
  return e;
}

void check_resources(const ChannelCellSpec& spec, const ResourceLimits& limits,
                     const std::string& how_to_raise) {
  if (spec.stages.size() > limits.max_stages) {
    throw std::invalid_argument("channel cell: " + std::to_string(spec.stages.size()) +
                                " closure-stress stages, at most " + std::to_string(limits.max_stages) +
                                " are allowed (is the stage step in the right unit?)");
  }
  const ResourceEstimate e = estimate_channel_cell(spec);
  if (!(e.memory_bytes <= limits.max_memory_bytes)) {
    constexpr double GiB = 1ULL << 30;
    throw std::invalid_argument(
        "channel cell would need ~" + g(e.memory_bytes / GiB) + " GiB (" + g(e.particles()) +
        " particles: rock " + g(e.rock_particles) + ", proppant " + g(e.proppant_particles) + "; " +
        g(e.grid_cells) + " neighbour-grid cells; " + g(e.face_nodes) + " rock-face nodes; cell side " +
        g(e.cell_side_m * 1e3) + " mm) but the limit is " + g(limits.max_memory_bytes / GiB) +
        " GiB: check the radii, tau and pillar size (raise the limit with " + how_to_raise + ")");
  }
}

}  // namespace chanfrac::dem
