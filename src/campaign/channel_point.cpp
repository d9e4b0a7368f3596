// Adapter PointSpec → dem_engine channel-cell scenario. The scenario is not part of this build yet; the
// runner reports that for every point (recorded as a failed point, never a crash of the campaign).
#include "campaign/channel_point.hpp"

#include <stdexcept>

namespace chanfrac::campaign {

PointRunner channel_cell_runner() {
  return [](const PointSpec&, const Progress&) -> PointResult {
    throw std::runtime_error("channel-cell DEM scenario not available in this build");
  };
}

}  // namespace chanfrac::campaign
