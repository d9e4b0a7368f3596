// The config keys of `chanfrac dem triaxial` / `dem calibrate-rock` (data/dem/triaxial-*.toml) and of
// `chanfrac dem pillar` (data/dem/pillar-*.toml): one key table each (config_keys.hpp), as the channel
// cell has (channel_cell_config.hpp). Each key appears once with its unit, kind, range and the spec field
// it sets in SI. What needs more than one key (the material file, mesh and grain-size reading, the
// porosity milestones) is resolved by the reader after every key is set.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dem_engine/config_keys.hpp"
#include "dem_engine/scenario_pillar.hpp"
#include "dem_engine/scenario_triaxial.hpp"

namespace chanfrac::dem {

/// What a triaxial config sets: the spec (its rock material excepted) and where the rock comes from.
struct TriaxialConfig {
  TriaxialSpec spec;
  std::string materials = "../materials/paper.mat";  ///< material file, relative to the config file
  std::string rock_material = "rock";
};

/// What a pillar config sets: the spec (proppant material, radii from a mesh and porosity milestones
/// excepted) and the inputs the reader resolves.
struct PillarConfig {
  PillarSpec spec;
  std::string materials = "../materials/paper.mat";  ///< material file, relative to the config file
  std::string proppant_material = "proppant";
  std::string mesh;                    ///< proppant.mesh: radii from the mesh catalogue ("" = none)
  std::string grain_size;              ///< proppant.grain_size reading of the mesh ("" = paper-radius)
  std::optional<double> r_min, r_max;  ///< proppant.radius_min_mm / _max_mm [m], over the mesh's
  double porosity_every_MPa = 5.0;     ///< loading.porosity_every_MPa: milestones every this stress
};

const std::vector<ConfigKey<TriaxialConfig>>& triaxial_keys();
const std::vector<ConfigKey<PillarConfig>>& pillar_keys();

/// Checks `value` against the key `name` and sets it (config_keys.hpp messages).
void apply_triaxial_key(TriaxialConfig& config, std::string_view name, const ConfigValue& value);
void apply_pillar_key(PillarConfig& config, std::string_view name, const ConfigValue& value);

/// The pillar's porosity milestones [Pa]: every_MPa, 2 every_MPa, ... up to max_stress [Pa] (1e-12
/// relative slack, so a milestone at max_stress itself is kept).
std::vector<double> porosity_milestones(double every_MPa, double max_stress);

}  // namespace chanfrac::dem
