// PointSpec::key(): a stable, file-name-safe identity built from the point's coordinates; the
// resolution's canonical text for the spec hash.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <map>
#include <string>
#include <variant>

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

bool PointSpec::conventional() const {
  const auto it = resolution.find("cell.layout");
  if (it == resolution.end()) return false;
  const auto* layout = std::get_if<std::string>(&it->second);
  return layout != nullptr && *layout == "uniform";
}

std::string PointSpec::key() const {
  return fmt::format("{}m{}_c{}_E{}_t{}_s{}", conventional() ? "u" : "", safe(mesh), num(concentration_kg_m2),
                     num(modulus_Pa / 1e9), num(tau), seed);
}

std::string resolution_hash_text(const std::map<std::string, dem::ConfigValue>& resolution) {
  std::map<std::string, std::string> canon;
  for (const auto& [name, value] : resolution) {
    const dem::CellKey* k = dem::find_channel_cell_key(name);
    std::string v;
    if (const auto* x = std::get_if<double>(&value)) v = fmt::format("{:a}", *x);
    if (const auto* b = std::get_if<bool>(&value)) v = fmt::format("{:a}", *b ? 1.0 : 0.0);
    if (const auto* s = std::get_if<std::string>(&value)) v = fmt::format("\"{}\"", *s);
    if (const auto* xs = std::get_if<std::vector<double>>(&value))
      v = fmt::format("{:a}", fmt::join(*xs, ";"));
    canon[std::string(k != nullptr && !k->old_name.empty() ? k->old_name : std::string_view(name))] = v;
  }
  std::string out;
  for (const auto& [name, v] : canon) out += fmt::format("{}:{},", name, v);
  return out;
}

}  // namespace chanfrac::campaign
