// PointSpec::key(): a stable, file-name-safe identity built from the point's coordinates.
#include <fmt/format.h>

#include <string>

#include "campaign/point.hpp"

namespace chanfrac::campaign {
namespace {

// Keep [A-Za-z0-9.-]; everything else (the mesh's '/', a '+' of an exponent, '_' which separates
// the fields) becomes '-', so the key stays one path component on every file system.
std::string safe(std::string s) {
  for (char& ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '.' || ch == '-';
    if (!ok) ch = '-';
  }
  return s;
}

// Nine significant digits: enough to tell plan values apart (expand() rejects collisions), short for
// the usual ones ("0.75", "32").
std::string num(double v) { return safe(fmt::format("{:.9g}", v)); }

}  // namespace

std::string PointSpec::key() const {
  return fmt::format("m{}_c{}_E{}_t{}_s{}", safe(mesh), num(concentration_kg_m2), num(modulus_Pa / 1e9),
                     num(tau), seed);
}

}  // namespace chanfrac::campaign
