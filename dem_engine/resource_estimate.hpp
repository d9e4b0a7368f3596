#pragma once
// What a channel cell will allocate, estimated from its spec before anything is built (issue 19, item 4):
// a spec whose particles, neighbour grid or stages would need more memory than the limit is a
// configuration error (std::invalid_argument naming the estimate, the limit and how to raise it), never
// a std::bad_alloc half-way through a run or a point stored as failed.
//
//   cell side l     = channel_cell_nominal(spec): l from (τ, r) by Eq. 5, or the fixed side and its r
//                     (the actual side differs by < a)
//   rock spheres    = 2 plates × L layers × (l / a)²,  a = 4 R_rock / √3 (BCC lattice constant);
//                     none for the half-space rock, which has 2 faces × n² grid nodes instead
//   proppant grains = c π r² / (ρ 4/3 π E[r³]),  E[r³] = (r_max⁴ − r_min⁴) / (4 (r_max − r_min)) for radii
//                     uniform in [r_min, r_max]
//   grid cells      = l² (h0 + 2 plate thickness) / (2 r_max)³   (neighbour grid cells of the largest grain)
//   memory          = bytes_per_particle × particles + bytes_per_grid_cell × grid cells
//                     + bytes_per_face_node × face nodes
// bytes_per_particle is an upper estimate (state arrays, neighbour pairs with their contact history,
// bonds); the estimate is meant to catch inputs that are off by orders of magnitude, not to budget.
#include <cstddef>
#include <string>

#include "dem_engine/scenario_channel_cell.hpp"

namespace chanfrac::dem {

struct ResourceLimits {
  double max_memory_bytes = 8.0 * (1ULL << 30);  ///< default 8 GiB
  std::size_t max_stages = 10000;                ///< closure-stress stages per run
};

struct ResourceEstimate {
  double cell_side_m = 0;
  double rock_particles = 0;
  double proppant_particles = 0;
  double grid_cells = 0;
  double face_nodes = 0;  ///< half-space rock only
  double memory_bytes = 0;
  std::size_t stages = 0;
  double particles() const { return rock_particles + proppant_particles; }
};

inline constexpr double bytes_per_particle = 2048.0;
inline constexpr double bytes_per_grid_cell = 16.0;
/// A half-space face node: 4 doubles of the face (u, p, force sum, target), the kernel and FFT arrays of
/// its half-space (~3 doubles per node on the n × (n/2 + 1) spectrum), ~56 B; rounded up.
inline constexpr double bytes_per_face_node = 128.0;

/// The estimate above; throws std::invalid_argument for a spec validate() refuses (τ, radii, …).
ResourceEstimate estimate_channel_cell(const ChannelCellSpec& spec);

/// Throws std::invalid_argument "channel cell needs ~X GiB (N particles: rock …, proppant …; M grid cells;
/// cell side l mm) but the limit is Y GiB: ... (raise it with <how_to_raise>)" or names the stage count
/// above limits.max_stages.
void check_resources(const ChannelCellSpec& spec, const ResourceLimits& limits,
                     const std::string& how_to_raise);

}  // namespace chanfrac::dem
