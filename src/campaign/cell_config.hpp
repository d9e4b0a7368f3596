#pragma once
// The channel-cell config file (`chanfrac dem cell CONFIG.toml`; data/dem/cell-ci.toml documents the
// keys): TOML sections [cell], [proppant], [rock], [loading], [pack] and top-level seed, threads,
// materials, rock_material, proppant_material, each key checked by the one key table
// (dem_engine/channel_cell_config.hpp) that also reads a campaign plan's [resolution].
#include <filesystem>
#include <string>
#include <string_view>

#include "dem_engine/scenario_channel_cell.hpp"
#include "dem_engine/scenario_config.hpp"

namespace chanfrac::campaign {

/// Parses config text; `source` names the file in messages and its folder resolves `materials`.
/// Throws std::invalid_argument "<source>:<line>: <key> ..." (unknown key, renamed key, wrong kind,
/// out of range), or "<source>: ..." for cross-key rules and the material file.
dem::ChannelCellSpec parse_cell_config(std::string_view text, const std::string& source);

/// Reads and parses a config file (throws std::invalid_argument if it cannot be read).
dem::ChannelCellSpec load_cell_config(const std::filesystem::path& file);

/// The `dem triaxial` / `dem calibrate-rock` config (data/dem/triaxial-ci.toml) and the `dem pillar`
/// config (data/dem/pillar-ci.toml), read alike through their key tables (dem_engine/scenario_config.hpp):
/// every key checked with "<source>:<line>: <key> = <value> ..." messages; `materials` comes back
/// resolved against the config file's folder. The reader of the command resolves the rest (materials,
/// mesh, overrides).
dem::TriaxialConfig parse_triaxial_config(std::string_view text, const std::string& source);
dem::TriaxialConfig load_triaxial_config(const std::filesystem::path& file);
dem::PillarConfig parse_pillar_config(std::string_view text, const std::string& source);
dem::PillarConfig load_pillar_config(const std::filesystem::path& file);

}  // namespace chanfrac::campaign
