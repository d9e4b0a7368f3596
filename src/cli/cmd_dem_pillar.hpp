#pragma once
// The pillar config as `dem pillar` reads it, shared with `dem calibrate-proppant` (cmd_dem_*.cpp).
#include <string>
#include <vector>

#include "dem_engine/material.hpp"
#include "dem_engine/scenario_pillar.hpp"

namespace chanfrac::cli {

/// Command-line overrides of a pillar config (empty / 0 / -1 / 1 = the config's value).
struct PillarOverrides {
  std::string mesh;
  std::string grain_size;      ///< empty: the config's proppant.grain_size, else paper-radius
  std::string pack_materials;  ///< material file whose proppant builds the pack (empty: the config's)
  double concentration = 0.0;
  int threads = -1;
  double rate_factor = 1.0;
};

struct LoadedPillar {
  dem::PillarSpec spec;
  std::vector<dem::Material> materials;  ///< the config's whole material set
  std::string material_path;
  std::string proppant_name;
};

/// The config's spec with the overrides (--mesh, --grain-size, --concentration, --rate-factor, --threads,
/// --pack-materials): radii from the mesh catalogue under the grain-size reading, then explicit proppant
/// radii over them. Throws UserError naming the file and key.
LoadedPillar read_pillar_config(const std::string& path, const PillarOverrides& o);

}  // namespace chanfrac::cli
