#pragma once
// TOML → channel-cell key/value pairs (dem_engine/channel_cell_config.hpp), shared by the config file
// reader (cell_config.cpp, `chanfrac dem cell`) and the plan reader (plan.cpp, [resolution]). Internal
// to the campaign library: included by those two .cpp files only (it brings in toml++).
#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dem_engine/channel_cell_config.hpp"

namespace chanfrac::campaign {

/// One value of a config, by its flattened name ("rock.radius_mm") and the line it is on.
struct CellEntry {
  std::string name;
  dem::ConfigValue value;
  std::int64_t line = 0;
};

/// Flattens `t`: a sub-table is a section (its keys become "section.key", recursively), except at a
/// list key (dem::KeyKind::numbers), where a table {start, step, max} is the list start, start +
/// step, ... up to max. Numbers, booleans, strings and arrays of numbers become values. Throws
/// std::invalid_argument "<source>:<line>: <name> ..." for any other value.
std::vector<CellEntry> flatten_cell_toml(const toml::table& t, const std::string& source,
                                         const std::string& prefix = "");

}  // namespace chanfrac::campaign
