// The DEM config files (channel cell, triaxial, pillar) and the TOML flattening shared with the plan
// reader (cell_config.hpp, cell_toml.hpp).
#include "campaign/cell_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "campaign/cell_toml.hpp"
#include "campaign/stage_range.hpp"
#include "dem_engine/channel_cell_config.hpp"
#include "dem_engine/material_file.hpp"

namespace chanfrac::campaign {
namespace {

[[noreturn]] void fail_at(const std::string& source, const toml::node& n, const std::string& what) {
  throw std::invalid_argument(fmt::format("{}:{}: {}", source, n.source().begin.line, what));
}

/// {start, step, max} → the stage list of campaign/stage_range.hpp (the plan's axes use the same).
std::vector<double> range_list(const toml::table& r, const std::string& source, const std::string& name) {
  std::vector<double> v;
  for (const char* part : {"start", "step", "max"}) {
    const toml::node* n = r.get(part);
    if (n == nullptr || !n->is_number()) fail_at(source, r, name + " needs numbers start, step and max");
    v.push_back(*n->value<double>());
  }
  for (auto&& [k, node] : r) {
    if (k.str() != "start" && k.str() != "step" && k.str() != "max")
      fail_at(source, node,
              fmt::format("{}.{} is not a known key (allowed: start, step, max)", name, k.str()));
  }
  try {
    return expand_stage_range(v[0], v[1], v[2], name);
  } catch (const std::invalid_argument& e) {
    fail_at(source, r, e.what());
  }
}

dem::ConfigValue value_of(const toml::node& n, const std::string& source, const std::string& name) {
  if (n.is_number()) return *n.value<double>();
  if (n.is_boolean()) return *n.value<bool>();
  if (n.is_string()) return *n.value<std::string>();
  if (n.is_array()) {
    std::vector<double> out;
    for (const toml::node& e : *n.as_array()) {
      if (!e.is_number()) fail_at(source, e, name + " entries must be numbers");
      out.push_back(*e.value<double>());
    }
    return out;
  }
  fail_at(source, n, name + " must be a number, true/false, a string or a list of numbers");
}

/// The file's text: TOML syntax errors as "<source>:<line>: ...".
toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}:{}: {}", source, e.source().begin.line, e.description()));
  }
}

/// Every flattened entry of `root` handed to `apply(config, name, value)`; its error gets file and line.
template <class Config, class Apply>
void apply_entries(const toml::table& root, const std::string& source, Config& config, Apply&& apply) {
  for (const CellEntry& e : flatten_cell_toml(root, source)) {
    try {
      apply(config, e.name, e.value);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(fmt::format("{}:{}: {}", source, e.line, err.what()));
    }
  }
}

/// A material file named in a config, relative to the config file's folder.
std::string material_path(const std::string& source, const std::string& materials) {
  std::filesystem::path mat = materials;
  if (mat.is_relative()) mat = std::filesystem::path(source).parent_path() / mat;
  return mat.string();
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument(fmt::format("cannot read config file {}", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::vector<CellEntry> flatten_cell_toml(const toml::table& t, const std::string& source,
                                         const std::string& prefix) {
  std::vector<CellEntry> out;
  for (auto&& [k, v] : t) {
    const std::string name = prefix + std::string(k.str());
    const dem::CellKey* key = dem::find_channel_cell_key(name);
    const std::int64_t line = v.source().begin.line;
    if (v.is_table() && key != nullptr && key->kind == dem::KeyKind::numbers) {
      out.push_back({name, range_list(*v.as_table(), source, name), line});
    } else if (v.is_table()) {
      for (CellEntry& e : flatten_cell_toml(*v.as_table(), source, name + ".")) out.push_back(std::move(e));
    } else {
      out.push_back({name, value_of(v, source, name), line});
    }
  }
  return out;
}

dem::ChannelCellSpec parse_cell_config(std::string_view text, const std::string& source) {
  const toml::table root = parse_toml(text, source);
  dem::ChannelCellConfig config;
  apply_entries(root, source, config,
                [](dem::ChannelCellConfig& c, const std::string& name, const dem::ConfigValue& v) {
                  dem::apply_channel_cell_key(c, name, v, dem::CellReader::dem_cell);
                });
  if (config.spec.stages.empty()) {
    throw std::invalid_argument(fmt::format("{}: required key loading.stress_MPa is missing", source));
  }
  try {
    const auto set = dem::load_materials(material_path(source, config.materials));
    config.spec.rock = dem::find_material(set, config.rock_material);
    config.spec.proppant = dem::find_material(set, config.proppant_material);
    return dem::finish_channel_cell(config);
  } catch (const std::invalid_argument& err) {
    throw std::invalid_argument(fmt::format("{}: {}", source, err.what()));
  }
}

dem::ChannelCellSpec load_cell_config(const std::filesystem::path& file) {
  return parse_cell_config(read_text(file), file.string());
}

dem::TriaxialConfig parse_triaxial_config(std::string_view text, const std::string& source) {
  dem::TriaxialConfig config;
  apply_entries(parse_toml(text, source), source, config, dem::apply_triaxial_key);
  config.materials = material_path(source, config.materials);
  return config;
}

dem::TriaxialConfig load_triaxial_config(const std::filesystem::path& file) {
  return parse_triaxial_config(read_text(file), file.string());
}

dem::PillarConfig parse_pillar_config(std::string_view text, const std::string& source) {
  dem::PillarConfig config;
  apply_entries(parse_toml(text, source), source, config, dem::apply_pillar_key);
  config.materials = material_path(source, config.materials);
  return config;
}

dem::PillarConfig load_pillar_config(const std::filesystem::path& file) {
  return parse_pillar_config(read_text(file), file.string());
}

}  // namespace chanfrac::campaign
