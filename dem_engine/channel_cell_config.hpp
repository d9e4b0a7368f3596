// The channel-cell config keys: the one table of everything a user may set on a ChannelCellSpec, read
// by `chanfrac dem cell` (TOML sections [cell], [rock], ... of data/dem/cell-*.toml) and by the campaign
// (the same names under a plan's [resolution], data/plans/*.toml). Each key appears once
// (channel_cell_keys()): its name with the unit, its kind, its allowed range, a doc string, the spec
// field it sets with the conversion to SI, who may set it, and the name it had in plans before the
// one naming (kept for the campaign's spec hash, so stored points stay valid). Readers flatten their
// TOML into "section.key" names and hand each value (a ConfigValue, config_keys.hpp) to
// apply_channel_cell_key().
//
// Adding a key is one entry in channel_cell_config.cpp; a key with a cross-key rule (rock E from E and
// E/E_c) is finished by finish_channel_cell().
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "dem_engine/config_keys.hpp"
#include "dem_engine/scenario_channel_cell.hpp"

namespace chanfrac::dem {

/// What a config sets: the spec itself plus inputs resolved after every key is read.
struct ChannelCellConfig {
  ChannelCellSpec spec;
  std::optional<double> rock_modulus;                ///< rock.modulus_GPa: macroscopic rock E [Pa]
  std::optional<double> rock_E_per_Ec;               ///< rock.E_per_Ec: E over the contact modulus E_c [-]
  std::optional<double> rock_contact_modulus;        ///< rock.contact_modulus_GPa: E_c given directly [Pa]
  std::string materials = "../materials/paper.mat";  ///< material file, relative to the config file
  std::string rock_material = "rock";
  std::string proppant_material = "proppant";
  std::vector<std::string> given;  ///< names of the keys set, in order (cross-key rules)
};

/// Which reader may set a key: any, or only `dem cell` (a campaign sets it from its plan's axes, seeds
/// or material file; CellKey::campaign_source says which).
enum class CellKeyScope { any, cell_only };

/// The reader handing a value to apply_channel_cell_key().
enum class CellReader { dem_cell, campaign };

/// The rock model a key belongs to: any, or only the bonded plates (refused under rock.model =
/// "half-space", which has no rock particles).
enum class CellKeyRock { any, bonded_plates };

struct CellKey {
  std::string_view name;  ///< "section.key" with the unit in the key ("rock.radius_mm")
  KeyKind kind;
  KeyRange range;         ///< numbers only
  std::string_view unit;  ///< edge unit of the value ("mm"; "" if none)
  std::string_view doc;   ///< one line for the docs and messages
  /// Sets the target field from a value of the key's kind, converted to SI.
  std::function<void(ChannelCellConfig&, const ConfigValue&)> set;
  CellKeyScope scope = CellKeyScope::any;
  std::string_view campaign_source;  ///< cell_only: what sets it in a campaign ("axes.tau")
  /// Name in plans before the one naming ("rock_radius_mm"); the campaign's spec hash uses it, and a
  /// config using it is told the new name. "" = none (hashed under `name`).
  std::string_view old_name;
  CellKeyRock rock = CellKeyRock::any;
};

/// Every key, in documentation order.
const std::vector<CellKey>& channel_cell_keys();

/// The key called `name`, or nullptr.
const CellKey* find_channel_cell_key(std::string_view name);

/// The key whose old (pre-one-naming) name is `old_name`, or nullptr.
const CellKey* find_renamed_channel_cell_key(std::string_view old_name);

/// Checks `value` against the key `name` (known, allowed for `reader`, of the right kind, in range,
/// whole when it must be) and sets it on `config`. Throws std::invalid_argument with a message that
/// starts with the key name, e.g. "rock.radius_mm = 500 is outside the allowed range (0, 100] mm" or
/// "rock_radius_mm was renamed: use rock.radius_mm"; callers prefix the file (and line).
void apply_channel_cell_key(ChannelCellConfig& config, std::string_view name, const ConfigValue& value,
                            CellReader reader);

/// The cross-key rules that need no point coordinates (ChannelCellConfig::given): the τ geometry's keys
/// (cell.geometry = "fixed-side" needs cell.side_mm and refuses cell.pillar_radius_mm; "fixed-radius"
/// refuses cell.side_mm), the layout's (proppant.areal_mass_kg_m2 needs cell.layout = "uniform") and
/// the rock model's (rock.model = "half-space" refuses every
/// CellKeyRock::bonded_plates key). Throws std::invalid_argument naming the keys.
void check_channel_cell_keys(const ChannelCellConfig& config);

/// The spec after every key: check_channel_cell_keys, then rock E_c from rock.contact_modulus_GPa, or
/// rock.modulus_GPa / rock.E_per_Ec (they go together; either form, not both). Throws
/// std::invalid_argument naming the keys.
ChannelCellSpec finish_channel_cell(const ChannelCellConfig& config);

}  // namespace chanfrac::dem
