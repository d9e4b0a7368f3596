// The shared checks of the DEM config key tables (config_keys.hpp).
#include "dem_engine/config_keys.hpp"

#include <charconv>
#include <cmath>

namespace chanfrac::dem {
namespace {

std::string number_text(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

std::string_view kind_text(KeyKind k) {
  switch (k) {
    case KeyKind::number:
      return "a number";
    case KeyKind::whole:
      return "a whole number";
    case KeyKind::flag:
      return "true or false";
    case KeyKind::text:
      return "a string";
    case KeyKind::numbers:
      return "a list of numbers";
  }
  return "?";
}

bool kind_matches(KeyKind k, const ConfigValue& v) {
  switch (k) {
    case KeyKind::number:
    case KeyKind::whole:
      return std::holds_alternative<double>(v);
    case KeyKind::flag:
      return std::holds_alternative<bool>(v);
    case KeyKind::text:
      return std::holds_alternative<std::string>(v);
    case KeyKind::numbers:
      return std::holds_alternative<std::vector<double>>(v);
  }
  return false;
}

}  // namespace

std::string KeyRange::text() const {
  std::string out(lo_open ? "(" : "[");
  out.append(number_text(lo)).append(", ").append(number_text(hi)).append("]");
  return out;
}

std::string config_value_text(const ConfigValue& value) {
  if (const auto* x = std::get_if<double>(&value)) return number_text(*x);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&value)) return "\"" + *s + "\"";
  std::string out = "[";
  for (double x : std::get<std::vector<double>>(value)) out += (out.size() > 1 ? ", " : "") + number_text(x);
  return out + "]";
}

void fail_key(std::string_view name, const ConfigValue& value, const std::string& problem) {
  throw std::invalid_argument(std::string(name) + " = " + config_value_text(value) + " " + problem);
}

void check_key_value(std::string_view name, KeyKind kind, const KeyRange& range, std::string_view unit,
                     const ConfigValue& value) {
  if (!kind_matches(kind, value)) fail_key(name, value, "must be " + std::string(kind_text(kind)));
  std::vector<double> values;
  if (const auto* x = std::get_if<double>(&value)) values.push_back(*x);
  if (const auto* xs = std::get_if<std::vector<double>>(&value)) values = *xs;
  if (kind == KeyKind::numbers && values.empty()) fail_key(name, value, "must not be empty");
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double x = values[i];
    const std::string where = values.size() > 1 || kind == KeyKind::numbers
                                  ? " (entry " + std::to_string(i + 1) + ")"
                                  : std::string();
    if (!std::isfinite(x) || !range.contains(x)) {
      fail_key(name, value,
               "is outside the allowed range " + range.text() + (unit.empty() ? "" : " ") +
                   std::string(unit) + where);
    }
    if (kind == KeyKind::whole && x != std::round(x)) fail_key(name, value, "must be a whole number");
    if (kind == KeyKind::numbers && i > 0 && !(x > values[i - 1])) {
      fail_key(name, value, "must be strictly increasing" + where);
    }
  }
}

}  // namespace chanfrac::dem
