// The core of the DEM config key tables: a value as read, a key's kind and allowed range, the checks and
// messages every table shares, and a key table over any config type. The channel cell
// (channel_cell_config.hpp), the triaxial test and the pillar (scenario_config.hpp) each hold one table;
// readers flatten their TOML into "section.key" names and hand each value to the table's apply.
//
// Messages start with the key: "sample.radius_mm = 500 is outside the allowed range [0.001, 100] mm",
// "seed = 1.5 must be a whole number", "pillar.radius is not a known key (known: ...)"; readers prefix the
// file and line.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace chanfrac::dem {

/// A config value as read: a number, a true/false flag, a text or a list of numbers.
using ConfigValue = std::variant<double, bool, std::string, std::vector<double>>;

enum class KeyKind { number, whole, flag, text, numbers };

/// Allowed range of a number (each entry of a list): [lo, hi], or (lo, hi] when lo_open.
struct KeyRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  [[nodiscard]] bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  [[nodiscard]] std::string text() const;  ///< "(0, 100]" or "[2, 100]"
};

/// A value as text for messages and the spec hash ("0.5", "true", "\"half-space\"", "[5, 10]").
std::string config_value_text(const ConfigValue& value);

/// Throws std::invalid_argument "<name> = <value> <problem>".
[[noreturn]] void fail_key(std::string_view name, const ConfigValue& value, const std::string& problem);

/// Checks `value` against a key's kind ("must be a number"), its range (every entry of a list, finite,
/// "is outside the allowed range [lo, hi] unit"), whole numbers and strictly increasing lists.
void check_key_value(std::string_view name, KeyKind kind, const KeyRange& range, std::string_view unit,
                     const ConfigValue& value);

/// One key of a table over config type `Config`.
template <class Config>
struct ConfigKey {
  std::string_view name;  ///< "section.key" with the unit in the key ("sample.radius_mm")
  KeyKind kind;
  KeyRange range;         ///< numbers only
  std::string_view unit;  ///< edge unit of the value ("mm"; "" if none)
  std::string_view doc;   ///< one line for the docs
  /// Sets the config from a value of the key's kind, converted to SI.
  std::function<void(Config&, const ConfigValue&)> set;
};

/// Checks `value` against the key `name` of `keys` (known, check_key_value) and sets it on `config`.
template <class Config>
void apply_config_key(const std::vector<ConfigKey<Config>>& keys, Config& config, std::string_view name,
                      const ConfigValue& value) {
  for (const ConfigKey<Config>& k : keys) {
    if (k.name != name) continue;
    check_key_value(name, k.kind, k.range, k.unit, value);
    k.set(config, value);
    return;
  }
  std::string list;
  for (const ConfigKey<Config>& k : keys) list += (list.empty() ? "" : ", ") + std::string(k.name);
  throw std::invalid_argument(std::string(name) + " is not a known key (known: " + list + ")");
}

/// Setter of `config.spec.*field` from a number times `scale` (edge unit -> SI) or a whole number.
template <class Config, class Spec, class T>
std::function<void(Config&, const ConfigValue&)> to_spec(T Spec::*field, double scale = 1.0) {
  return [field, scale](Config& c, const ConfigValue& v) {
    c.spec.*field = static_cast<T>(std::get<double>(v) * scale);
  };
}

/// Setter of a text field of the config itself.
template <class Config>
std::function<void(Config&, const ConfigValue&)> to_text(std::string Config::*field) {
  return [field](Config& c, const ConfigValue& v) { c.*field = std::get<std::string>(v); };
}

}  // namespace chanfrac::dem
