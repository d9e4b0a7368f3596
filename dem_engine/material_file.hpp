// A std-only reader and writer for material files (data/materials/*.mat).
//
// Format: '#' starts a comment; `[name]` opens a material; inside, lines `key = value` with a number
// value. Keys are the Material fields: density, contact_modulus, kn_factor, ks_factor, friction,
// bond_modulus, bond_kn_factor, bond_ks_factor, bond_tensile_strength, bond_shear_strength,
// bond_radius_multiplier (SI units; every one required once per material), and optionally
// contact_model = linear | hertz-mindlin (default linear; quotes allowed) with, for hertz-mindlin,
// youngs_modulus [Pa] and poisson_ratio [-] (then required). Each material is validated (validate()).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "dem_engine/material.hpp"

namespace chanfrac::dem {

/// Parses material text; `source_name` is used in messages. Throws std::invalid_argument with
/// "<source>:<line>: key '<key>' ..." for unknown keys, duplicates, missing keys (line of the section),
/// non-numeric values and values outside the allowed range (the message states the range).
std::vector<Material> parse_materials(std::string_view text, const std::string& source_name);

/// Largest material file load_materials reads (a material set takes a few hundred bytes).
inline constexpr std::size_t max_material_file_bytes = std::size_t{1} << 20;

/// Reads and parses a material file (throws std::invalid_argument if it cannot be read, is a directory
/// or is larger than max_material_file_bytes).
std::vector<Material> load_materials(const std::string& path);

/// The text of a material file holding `set` (each value in the shortest form that reads back exactly),
/// after `header` (comment lines, written as given). parse_materials(format_materials(s, h)) == s.
std::string format_materials(const std::vector<Material>& set, const std::string& header = {});
/// Writes format_materials to `path` (throws std::invalid_argument if it cannot be written).
void save_materials(const std::string& path, const std::vector<Material>& set,
                    const std::string& header = {});

/// The material called `name` in `set`; throws std::invalid_argument listing the available names.
const Material& find_material(const std::vector<Material>& set, std::string_view name);

}  // namespace chanfrac::dem
