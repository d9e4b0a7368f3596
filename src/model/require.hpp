#pragma once
// Internal to the model library: argument checks that throw std::invalid_argument with a message
// naming the field, its value and the allowed range ("porosity = 1.2 is outside the allowed range (0, 1)").
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace chanfrac::model::detail {

/// Shortest decimal form that reads back to the same double ("0.35", "1e-06", "nan").
inline std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

[[noreturn]] inline void reject(std::string_view name, double value, std::string_view allowed) {
  throw std::invalid_argument(std::string(name) + " = " + num(value) + " is outside the allowed range " +
                              std::string(allowed));
}

/// lo < v < hi (NaN fails).
inline void require_open(std::string_view name, double v, double lo, double hi) {
  if (!(v > lo && v < hi)) reject(name, v, "(" + num(lo) + ", " + num(hi) + ")");
}

/// 0 < v < ∞ (NaN and ∞ fail).
inline void require_positive(std::string_view name, double v) {
  if (!(v > 0.0 && std::isfinite(v))) reject(name, v, "(0, inf)");
}

/// 0 ≤ v < ∞.
inline void require_non_negative(std::string_view name, double v) {
  if (!(v >= 0.0 && std::isfinite(v))) reject(name, v, "[0, inf)");
}

}  // namespace chanfrac::model::detail
