#pragma once
// Pillar profiles with failed bonds by mode (paper Fig. 22): the per-stage CSV snapshot that `dem cell
// --profile-csv` and `dem pillar --profile-csv` write, and `dem profile-figure`, which draws them.
#include <cstddef>
#include <filesystem>

#include "dem_engine/world.hpp"

namespace chanfrac::cli {

/// grains_NNN.csv (x_mm, y_mm, z_mm, radius_mm, material name: every particle) and failed_bonds_NNN.csv
/// (x_mm, y_mm, z_mm of the failed bond's midpoint between the two centres now, periodic image resolved; mode
/// tension or shear; failure_step) of `world` in `dir`, NNN = `index` (three digits, as the VTK snapshots).
void write_profile_csv(const dem::World& world, const std::filesystem::path& dir, std::size_t index);

}  // namespace chanfrac::cli
