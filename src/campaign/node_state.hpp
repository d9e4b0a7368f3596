#pragma once
// The state of a response-table node (DESIGN.md §10 "Closed fractures"; docs/formats.md "Node states"):
// one home for when a fracture counts as closed, used by the assembly and the tests.
//
// One seed's record at stage k (closure stress σ_k) is
//   - closed    when the fracture closed at or below σ_k: the faces touched over the pillar footprint (the
//               channel cell stops loading there, so the record ends before σ_k), or a recorded stage
//               σ_j ≤ σ_k has channel aperture w_f ≤ closed_aperture_fraction × d_ave (the channel faces
//               meet within a tenth of a mean grain); more stress never reopens a closed fracture;
//   - open      when stage k is recorded, converged and inside the conductivity model's domain
//               (0 < φ < 1, w_f > 0), and the fracture is not closed;
//   - unsettled otherwise (an unconverged stage, or outside the domain without closing).
// A node over its seeds, once every planned seed finished, is closed when more of its seeds are closed
// than open, open when none is unsettled and the open seeds are at least as many as the closed ones; else
// (a seed missing or failed, or unsettled seeds without a closed majority) a hole. An open node's values are
// the means over its open seeds; a closed node conducts K = 0.
#include <cstddef>
#include <vector>

#include "campaign/point.hpp"
#include "dem_engine/scenario_channel_cell.hpp"

namespace chanfrac::campaign {

/// A channel aperture at or below this fraction of the mesh's mean DEM grain diameter closes the
/// fracture (the faces are within a tenth of a grain of each other across the channel; the channel
/// cell's own rule, dem::channel_closed, which ends its loading with loading.stop_when_closed) [-].
inline constexpr double closed_aperture_fraction = dem::kClosedApertureFraction;

enum class SeedState { open, closed, unsettled };
enum class NodeState { open, closed, hole };

/// The state of `r` at each of the plan's `stages` stages (d_ave_m: the mesh's mean DEM grain diameter,
/// (d_min + d_max)/2). A record shorter than `stages` closed at its first missing stage (the channel
/// cell's only early stop). Throws std::invalid_argument if r holds more stages than the plan.
std::vector<SeedState> seed_states(const PointResult& r, std::size_t stages, double d_ave_m);

/// The node's state from its finished seeds' states at one stage, `planned` the plan's seed count.
NodeState node_state(const std::vector<SeedState>& finished, std::size_t planned);

}  // namespace chanfrac::campaign
