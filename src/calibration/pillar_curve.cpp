// Pillar-compression curve CSV (see pillar_curve.hpp). The text layer (lines, cells, strict numbers) is
// the well reader's (wells/csv.hpp); this file knows the columns and their units.
#include "calibration/pillar_curve.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wells/csv.hpp"

namespace chanfrac::calibration {
namespace {

struct Unit {
  std::string_view column;
  double to_si;
};

// One conversion per column name; psi = 6894.757 Pa.
constexpr std::array<Unit, 2> strain_columns{{{"strain", 1.0}, {"strain_percent", 0.01}}};
constexpr std::array<Unit, 4> stress_columns{
    {{"stress_MPa", 1e6}, {"stress_kPa", 1e3}, {"stress_Pa", 1.0}, {"stress_psi", 6894.757}}};

template <std::size_t N>
std::string names(const std::array<Unit, N>& units) {
  std::string s;
  for (const Unit& u : units) s += (s.empty() ? "" : ", ") + std::string(u.column);
  return s;
}

struct Column {
  std::size_t index = 0;
  std::string name;
  double to_si = 1.0;
};

template <std::size_t N>
Column find_column(const std::vector<std::string>& header, const std::array<Unit, N>& units,
                   const std::string& where, const char* what) {
  std::optional<Column> found;
  for (std::size_t i = 0; i < header.size(); ++i) {
    for (const Unit& u : units) {
      if (wells::csv::lower(header[i]) != wells::csv::lower(std::string(u.column))) continue;
      if (found) {
        throw std::invalid_argument(
            fmt::format("{}: two {} columns, '{}' and '{}'; keep one", where, what, found->name, header[i]));
      }
      found = Column{i, header[i], u.to_si};
    }
  }
  if (!found) {
    throw std::invalid_argument(fmt::format(
        "{}: no {} column; the header needs one of: {} (units in the name)", where, what, names(units)));
  }
  return *found;
}

[[noreturn]] void bad_value(const std::string& where, const Column& c, const std::string& cell,
                            const std::string& range) {
  throw std::invalid_argument(
      fmt::format("{}: column '{}' (column {}): value '{}' {}", where, c.name, c.index + 1, cell, range));
}

double cell_value(const std::vector<std::string>& cells, const Column& c, const std::string& where) {
  if (c.index >= cells.size()) {
    throw std::invalid_argument(
        fmt::format("{}: {} cells, but column '{}' is column {}", where, cells.size(), c.name, c.index + 1));
  }
  const std::optional<double> v = wells::csv::to_number(cells[c.index]);
  if (!v) bad_value(where, c, cells[c.index], "is not a number");
  return *v * c.to_si;
}

}  // namespace

PillarCurve parse_pillar_curve(std::string_view text, const std::string& name) {
  wells::csv::check_text(text, name);
  wells::csv::Lines lines{text};
  std::string_view line;
  std::vector<std::string> cells;
  std::optional<Column> strain_col;
  std::optional<Column> stress_col;
  PillarCurve curve;
  while (lines.next(line)) {
    const std::string t = wells::csv::trim(line);
    if (t.empty() || t.front() == '#') continue;
    const std::string where = fmt::format("{}:{}", name, lines.number);
    if (!wells::csv::split_csv(t, cells)) throw std::invalid_argument(where + ": unterminated quote");
    if (!strain_col) {
      strain_col = find_column(cells, strain_columns, where, "strain");
      stress_col = find_column(cells, stress_columns, where, "stress");
      continue;
    }
    const double e = cell_value(cells, *strain_col, where);
    const double s = cell_value(cells, *stress_col, where);
    if (!(e >= 0.0 && e <= 0.95))
      bad_value(where, *strain_col, cells[strain_col->index], "outside [0, 0.95] (as strain)");
    if (!curve.strain.empty() && !(e > curve.strain.back())) {
      bad_value(where, *strain_col, cells[strain_col->index],
                fmt::format("not above the previous row's strain {} (strain must increase strictly)",
                            curve.strain.back()));
    }
    if (!(s >= -10e6 && s <= 10e9))
      bad_value(where, *stress_col, cells[stress_col->index], "outside [-10, 10000] MPa");
    curve.strain.push_back(e);
    curve.stress.push_back(s);
  }
  if (!strain_col) throw std::invalid_argument(wells::csv::no_header(text, name));
  if (curve.strain.size() < 3) {
    throw std::invalid_argument(
        fmt::format("{}: {} data rows; a curve needs at least 3", name, curve.strain.size()));
  }
  double top = 0.0;
  for (double s : curve.stress) top = std::max(top, s);
  if (!(top > 0.0))
    throw std::invalid_argument(fmt::format("{}: no positive stress (compression positive)", name));
  return curve;
}

PillarCurve load_pillar_curve(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::invalid_argument(path + ": is a directory, not a curve file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  // Read in blocks and stop at the bound (a device such as /dev/zero never ends).
  constexpr std::size_t max_bytes = std::size_t{64} << 20;
  std::string text;
  std::array<char, 65536> buf{};
  while (in.read(buf.data(), buf.size()) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw std::invalid_argument(path + ": larger than 64 MiB; not a curve file");
  }
  return parse_pillar_curve(text, path);
}

}  // namespace chanfrac::calibration
