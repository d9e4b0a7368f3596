// Internal to dem_engine: helpers shared by the specimen builders (specimen.cpp: lattices and bonds;
// specimen_pack.cpp: radius expansion).
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "dem_engine/require.hpp"
#include "dem_engine/specimen.hpp"

namespace chanfrac::dem::specimen_detail {

inline std::string num(double v) { return detail::format_number(v); }

[[noreturn]] inline void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("", field, value, "in " + range);
}

/// Uniform double in [0, 1) from the top 53 bits (portable across standard libraries).
inline double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11U) * 0x1.0p-53; }

inline double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

inline void check_region(const CylinderRegion& c, const char* field) {
  if (!(c.radius > 0.0) || !std::isfinite(c.radius))
    bad(std::string(field) + ".radius", c.radius, "(0, inf) m");
  if (!(c.z_hi > c.z_lo)) {
    bad(std::string(field) + ".z_hi", c.z_hi, "(z_lo = " + num(c.z_lo) + ", inf) m");
  }
}

inline void check_region(const BoxRegion& b, const char* field) {
  const double lo[3] = {b.lo.x, b.lo.y, b.lo.z};
  const double hi[3] = {b.hi.x, b.hi.y, b.hi.z};
  const char* names[3] = {".hi.x", ".hi.y", ".hi.z"};
  for (std::size_t k = 0; k < 3; ++k) {
    if (!(hi[k] > lo[k])) bad(std::string(field) + names[k], hi[k], "(lo = " + num(lo[k]) + ", inf) m");
  }
}

}  // namespace chanfrac::dem::specimen_detail
