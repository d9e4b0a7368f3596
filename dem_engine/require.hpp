// Internal: the one way dem_engine rejects a bad input value (not part of the public API).
// Message: "<context>: <field> = <value> must be <allowed>", the value with 6 significant digits.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace chanfrac::dem::detail {

inline std::string format_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// Throws std::invalid_argument; `allowed` reads after "must be", e.g. "in (0, inf)" or "> r_min".
/// An empty `context` leaves the prefix out.
[[noreturn]] inline void reject(std::string_view context, const std::string& field, double value,
                                const std::string& allowed) {
  std::string msg = context.empty() ? std::string() : std::string(context) + ": ";
  msg += field + " = " + format_number(value) + " must be " + allowed;
  throw std::invalid_argument(msg);
}

}  // namespace chanfrac::dem::detail
