#pragma once
// The production PointRunner: one campaign point as a channel-cell DEM run (DESIGN.md §5, paper Fig. 3).
// It maps a PointSpec (mesh diameters, concentration, E, τ, seed, stages, resolution map) onto the
// dem_engine channel-cell scenario and its per-stage measurements onto StageRecords.
#include "campaign/point.hpp"

namespace chanfrac::campaign {

/// The runner `chanfrac campaign run` uses. Thread-safe: each call builds its own scenario.
/// In a build without the channel-cell scenario every call throws std::runtime_error, so each point
/// is recorded in the store as failed with that message.
PointRunner channel_cell_runner();

}  // namespace chanfrac::campaign
