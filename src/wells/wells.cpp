// Well CSV reader: a table of column specs drives parsing, unit conversion and range checks.
#include "wells/wells.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <system_error>

#include "json/document.hpp"
#include "model/conductivity.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"
#include "text/number.hpp"
#include "text/suggest.hpp"
#include "wells/csv.hpp"
#include "wells/field_units.hpp"

namespace chanfrac::wells {

namespace {

using namespace csv;

constexpr double inf = std::numeric_limits<double>::infinity();

/// Allowed interval of a numeric column; open or closed at each end.
struct Range {
  double lo;
  double hi;
  bool lo_closed;
  bool hi_closed;

  bool contains(double v) const {
    const bool above = lo_closed ? v >= lo : v > lo;
    const bool below = hi_closed ? v <= hi : v < hi;
    return above && below;
  }
  std::string text() const {
    auto num = [](double v) { return text::significant(v, 6); };
    if (hi == inf) return std::string(lo_closed ? ">= " : "> ") + num(lo);
    return std::string(lo_closed ? "[" : "(") + num(lo) + ", " + num(hi) + (hi_closed ? "]" : ")");
  }
};

constexpr Range positive{0.0, inf, false, false};
constexpr Range non_negative{0.0, inf, true, false};
constexpr Range unit_open{0.0, 1.0, false, false};

enum class Kind { id, type, mesh, required_number, number };

struct Column {
  ColumnSpec spec;
  Kind kind;
  Range range{positive};
  double to_si = 1.0;                               ///< multiply the file's value by this
  double Well::*required = nullptr;                 ///< for Kind::required_number
  std::optional<double> Well::*optional = nullptr;  ///< for Kind::number
  bool whole = false;                               ///< a count: the value must be a whole number
  /// A field-unit column: its value is first converted to the SI column's unit (× this), then to SI
  /// (× to_si), the SI column's own path: a field file and the SI file of its converted values give
  /// bit-identical wells.
  double field_to_si_column = 1.0;
};

/// A column whose value counts something (never truncated: 2.5 perforations is an error).
Column whole(Column c) {
  c.whole = true;
  return c;
}

Column text(std::string_view name, std::string_view meaning, Kind kind) {
  return Column{{name, true, meaning}, kind};
}
Column required(std::string_view name, std::string_view meaning, Range r, double to_si, double Well::*m) {
  return Column{{name, true, meaning}, Kind::required_number, r, to_si, m, nullptr};
}
Column optional(std::string_view name, std::string_view meaning, Range r, double to_si,
                std::optional<double> Well::*m) {
  return Column{{name, false, meaning}, Kind::number, r, to_si, nullptr, m};
}

/// The SI columns plus, for each quantity of field_units.hpp, its field-unit column: the SI column's
/// copy with the field name, the field unit's conversion and the same range (plausibility is checked
/// apart, unit_checks).
const std::vector<Column>& with_field_units(const std::vector<Column>& si) {
  static const std::vector<Column> all = [&si] {
    static std::vector<std::string> meanings;  // storage of the field columns' meanings
    meanings.reserve(unit_quantities().size());
    std::vector<Column> out = si;
    for (const UnitQuantity& q : unit_quantities()) {
      const auto it =
          std::find_if(si.begin(), si.end(), [&q](const Column& c) { return c.spec.name == q.si_column; });
      Column f = *it;
      f.spec.name = q.field_column;
      f.field_to_si_column = q.field_to_si;
      f.range.lo /= q.field_to_si;
      if (f.range.hi != inf) f.range.hi /= q.field_to_si;
      meanings.push_back(std::string(q.si_column) + " in " + std::string(q.field_unit) + " (1 " +
                         std::string(q.field_unit) + " = " + text::significant(q.field_to_si, 7) + " " +
                         std::string(q.si_unit) + "); one of the two per file");
      f.spec.meaning = meanings.back();
      out.push_back(f);
    }
    return out;
  }();
  return all;
}

const std::vector<Column>& columns() {
  using units::GPa;
  using units::millidarcy;
  using units::minute;
  using units::mm;
  using units::MPa;
  static const std::vector<Column> cols = {
      text("id", "well name, non-empty", Kind::id),
      text("type", "fracturing type: channel or conventional (case-insensitive)", Kind::type),
      required("min_horizontal_stress_MPa", "minimum horizontal stress = closure stress sigma [MPa], > 0",
               positive, MPa, &Well::min_horizontal_stress_Pa),
      required("modulus_GPa", "rock Young's modulus E [GPa], > 0", positive, GPa, &Well::modulus_Pa),
      text("mesh", "proppant mesh: a label of the catalogue (40/70, 30/50, 20/40; model/mesh.hpp)",
           Kind::mesh),
      optional("concentration_kg_m2",
               "proppant areal concentration over the pillar footprint [kg/m^2], > 0; empty => 8", positive,
               1.0, &Well::concentration_kg_m2),
      optional("poisson_ratio", "rock Poisson ratio [-], in (-1, 0.5)", Range{-1.0, 0.5, false, false}, 1.0,
               &Well::poisson_ratio),
      optional("depth_top_m", "top of the treated interval [m], >= 0", non_negative, 1.0, &Well::depth_top_m),
      optional("depth_bottom_m", "bottom of the treated interval [m], >= depth_top_m", non_negative, 1.0,
               &Well::depth_bottom_m),
      optional("pay_zone_m", "pay-zone thickness [m], > 0", positive, 1.0, &Well::pay_zone_m),
      optional("pressure_coefficient_lo_g_cm3", "reservoir pressure coefficient, low end [g/cm^3], > 0",
               positive, 1.0, &Well::pressure_coefficient_lo_g_cm3),
      optional("pressure_coefficient_hi_g_cm3", "pressure coefficient, high end [g/cm^3], >= low end",
               positive, 1.0, &Well::pressure_coefficient_hi_g_cm3),
      optional("permeability_mD", "reservoir permeability [mD], > 0", positive, millidarcy,
               &Well::permeability_m2),
      optional("porosity_lo_fraction", "reservoir porosity, low end [-], in (0, 1)", unit_open, 1.0,
               &Well::porosity_lo),
      optional("porosity_hi_fraction", "reservoir porosity, high end [-], in (0, 1), >= low end", unit_open,
               1.0, &Well::porosity_hi),
      optional("t_p_min", "pumped pulse time with proppant t_p [min], > 0 (needs t_f_min)", positive, minute,
               &Well::t_p_s),
      optional("t_f_min", "pumped pulse time of clean fluid t_f [min], > 0 (needs t_p_min)", positive, minute,
               &Well::t_f_s),
      optional("proppant_volume_m3", "proppant volume pumped [m^3], > 0", positive, 1.0,
               &Well::proppant_volume_m3),
      optional("lambda_reported", "lambda = E/sigma as the source reports it [-], > 0", positive, 1.0,
               &Well::lambda_reported),
      optional("tau_reported", "time ratio t_p/t_f as the source reports it [-], in (0, 3.66)",
               Range{0.0, model::tau_max, false, false}, 1.0, &Well::tau_reported),
      optional("pump_rate_m3_min", "total pump rate Q for the pulse schedule [m^3/min], > 0", positive,
               1.0 / minute, &Well::pump_rate_m3_per_s),
      optional("pump_rate_lo_m3_min", "reported pump rate, low end [m^3/min], > 0 (informational)", positive,
               1.0 / minute, &Well::pump_rate_lo_m3_per_s),
      optional("pump_rate_hi_m3_min", "reported pump rate, high end [m^3/min], >= low end", positive,
               1.0 / minute, &Well::pump_rate_hi_m3_per_s),
      whole(optional("perforations",
                     "number of perforations (clusters) taking fluid N [-], a whole number >= 1",
                     Range{1.0, inf, true, false}, 1.0, &Well::perforations)),
      optional("perforation_efficiency", "effective perforation rate eta [-], in (0, 1]",
               Range{0.0, 1.0, false, true}, 1.0, &Well::perforation_efficiency),
      optional("initial_aperture_mm", "fracture aperture when the pillar is placed w0 [mm], > 0", positive,
               mm, &Well::initial_aperture_m),
      optional("pillar_radius_mm", "target pillar radius r [mm], > 0 (or pulse_period_min, not both)",
               positive, mm, &Well::pillar_radius_m),
      optional("pulse_period_min", "target pulse period t_p + t_f [min], > 0 (or pillar_radius_mm)", positive,
               minute, &Well::pulse_period_s),
      optional("half_length_m",
               "propped fracture half-length x_f [m], > 0 (else estimated from the proppant)", positive, 1.0,
               &Well::half_length_m),
      optional("bottomhole_flowing_pressure_MPa",
               "bottom-hole flowing pressure p_wf [MPa], >= 0 and < sigma_hmin (the table is then read at "
               "sigma_hmin - p_wf)",
               non_negative, MPa, &Well::flowing_pressure_Pa),
  };
  return with_field_units(cols);
}

struct RowParser {
  const std::string& name;
  int line;
  std::string id;
  std::vector<WellError> errors;

  void error(const std::string& column, const std::string& value, const std::string& problem) {
    std::string msg = name + ":" + std::to_string(line) + ":";
    if (!id.empty()) msg += " well '" + id + "':";
    if (!column.empty()) msg += " column '" + column + "'";
    if (!column.empty() || !value.empty()) msg += " value '" + value + "':";
    msg += " " + problem;
    errors.push_back(WellError{line, column, value, msg, id});
  }
};

/// A numeric cell that passed its checks: the value as written (in the column's unit) and in SI.
struct CheckedNumber {
  double file_value;
  double si;
};

/// A numeric cell converted to SI, or an error naming the column: not a number, out of range, not a
/// whole number for a count, or too large to convert (1e303 MPa is infinite in Pa).
std::optional<CheckedNumber> checked_number(RowParser& p, const Column& c, const std::string& cell) {
  const std::string col(c.spec.name);
  const auto v = to_number(cell);
  if (!v) {
    p.error(col, cell, "not a number (allowed: " + c.range.text() + ")");
  } else if (!c.range.contains(*v)) {
    p.error(col, cell, "out of range (allowed: " + c.range.text() + ")");
  } else if (c.whole && *v != std::floor(*v)) {
    p.error(col, cell, "must be a whole number (allowed: " + c.range.text() + ")");
  } else if (const double si = *v * c.field_to_si_column * c.to_si;
             !std::isfinite(si) || (si == 0.0 && *v != 0.0)) {
    p.error(col, cell, "too large or too small to convert to SI units (allowed: " + c.range.text() + ")");
  } else {
    return CheckedNumber{*v, si};
  }
  return std::nullopt;
}

/// One unit per quantity per file: a header naming both the SI and the field column of one is refused.
void check_units_once(const std::map<std::string, int>& seen, const std::string& name, int line_no) {
  for (const UnitQuantity& q : unit_quantities()) {
    if (seen.count(std::string(q.si_column)) && seen.count(std::string(q.field_column))) {
      throw std::runtime_error(name + ":" + std::to_string(line_no) + ": columns '" +
                               std::string(q.si_column) + "' and '" + std::string(q.field_column) +
                               "' give the same quantity in two units; keep one per file");
    }
  }
}

/// Plausible limits of every quantity with a field unit (a refusal names the unit the value would be
/// plausible in), and the echo of each field-unit value converted ("7250 psi = 49.99 MPa"). `accepted`
/// holds, per column, the value as written of a cell that passed checked_number; a cell that did not has
/// its error already and is not judged again.
void unit_checks(RowParser& p, Well& w, const std::vector<const Column*>& header,
                 const std::vector<std::optional<double>>& accepted, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    bool is_field = false;
    const UnitQuantity* q = unit_quantity_of(header[i]->spec.name, is_field);
    if (!q || !accepted[i]) continue;
    const double v = *accepted[i];
    if (const std::string why = plausibility_problem(*q, is_field, v); !why.empty()) {
      p.error(std::string(header[i]->spec.name), cells[i], why);
    } else if (is_field) {
      w.unit_echoes.push_back(std::string(q->field_column) + " " + conversion_echo(*q, v));
    }
  }
}

/// Cross-column checks once every cell of a row is read.
void check_row(RowParser& p, const Well& w) {
  auto pair_order = [&](const std::optional<double>& lo, const std::optional<double>& hi, const char* lo_col,
                        const char* hi_col, double to_si) {
    if (lo && hi && *hi < *lo) {
      p.error(hi_col, text::significant(*hi / to_si, 6),
              std::string("must be >= ") + lo_col + " (allowed: >= the low end)");
    }
  };
  pair_order(w.depth_top_m, w.depth_bottom_m, "depth_top_m", "depth_bottom_m", 1.0);
  pair_order(w.pressure_coefficient_lo_g_cm3, w.pressure_coefficient_hi_g_cm3,
             "pressure_coefficient_lo_g_cm3", "pressure_coefficient_hi_g_cm3", 1.0);
  pair_order(w.porosity_lo, w.porosity_hi, "porosity_lo_fraction", "porosity_hi_fraction", 1.0);
  pair_order(w.pump_rate_lo_m3_per_s, w.pump_rate_hi_m3_per_s, "pump_rate_lo_m3_min", "pump_rate_hi_m3_min",
             1.0 / units::minute);
  if (w.t_p_s.has_value() != w.t_f_s.has_value()) {
    p.error(w.t_p_s ? "t_f_min" : "t_p_min", "", "required when the other pulse time is given");
  } else if (w.t_p_s && w.t_f_s) {
    const double tau = *w.t_p_s / *w.t_f_s;
    if (!(tau > 0.0 && tau < model::tau_max)) {
      p.error("t_p_min/t_f_min", text::significant(tau, 6),
              "pumped tau = t_p/t_f outside the allowed range (0, " + std::to_string(model::tau_max) + ")");
    }
  }
  if (w.pillar_radius_m && w.pulse_period_s) {
    p.error("pulse_period_min", "", "give pillar_radius_mm or pulse_period_min, not both");
  }
}

/// A second row with the id of an earlier one is an error (which well would the output mean?).
void check_duplicate_ids(WellFile& out, const std::string& name) {
  std::map<std::string, int> first;
  std::vector<Well> kept;
  for (Well& w : out.wells) {
    const auto [it, fresh] = first.emplace(w.id, w.line);
    if (fresh) {
      kept.push_back(std::move(w));
      continue;
    }
    out.errors.push_back(WellError{w.line, "id", w.id,
                                   name + ":" + std::to_string(w.line) + ": well '" + w.id +
                                       "': column 'id' value '" + w.id + "': duplicate id (first on line " +
                                       std::to_string(it->second) + ")",
                                   w.id});
  }
  out.wells = std::move(kept);
  std::stable_sort(out.errors.begin(), out.errors.end(),
                   [](const WellError& a, const WellError& b) { return a.line < b.line; });
}

/// The column of each cell position of the header line; throws naming the line for an unknown column
/// (with a suggestion), a column given twice, one quantity in two units, or a missing required column.
std::vector<const Column*> read_header(const std::vector<std::string>& cells, const std::string& name,
                                       int line_no) {
  const std::string at = name + ":" + std::to_string(line_no) + ": ";
  const auto& cols = columns();
  std::vector<const Column*> header;
  std::map<std::string, int> seen;
  for (const auto& cell : cells) {
    auto it = std::find_if(cols.begin(), cols.end(), [&](const Column& c) { return c.spec.name == cell; });
    if (it == cols.end()) {
      std::string known;
      std::vector<std::string> names;
      for (const auto& c : cols) known += (known.empty() ? "" : ", ") + names.emplace_back(c.spec.name);
      throw std::runtime_error(at + "unknown column '" + cell + "'" + text::did_you_mean(cell, names) +
                               " (known columns: " + known + "; see data/wells/README.md)");
    }
    if (seen[cell]++) throw std::runtime_error(at + "column '" + cell + "' appears twice");
    header.push_back(&*it);
  }
  check_units_once(seen, name, line_no);
  for (const auto& c : cols) {
    bool is_field = false;
    const UnitQuantity* q = unit_quantity_of(c.spec.name, is_field);
    if (is_field) continue;  // a field column stands in for its SI column
    if (q && seen.count(std::string(q->field_column))) continue;
    if (c.spec.required && !seen.count(std::string(c.spec.name))) {
      throw std::runtime_error(at + "missing required column '" + std::string(c.spec.name) + "' (" +
                               std::string(c.spec.meaning) + ")");
    }
  }
  return header;
}

/// One non-empty cell of a data row into `w`; its problems become errors of `p`. A numeric cell that
/// passed checked_number leaves its value as written in `accepted` (for unit_checks).
void read_cell(RowParser& p, const Column& c, const std::string& cell, Well& w,
               std::optional<double>& accepted) {
  const std::string col(c.spec.name);
  switch (c.kind) {
    case Kind::id:
      w.id = cell;
      break;
    case Kind::type: {
      const std::string t = lower(cell);
      if (t != "channel" && t != "conventional") {
        p.error(col, cell, "unknown fracturing type (allowed: channel, conventional)");
      }
      w.fracturing_type = t;
      break;
    }
    case Kind::mesh: {
      if (!model::is_proppant_mesh(cell)) {
        p.error(col, cell, "unknown mesh (allowed: " + model::proppant_mesh_labels() + ")");
      }
      w.mesh = cell;
      break;
    }
    case Kind::required_number:
    case Kind::number: {
      const auto v = checked_number(p, c, cell);
      if (!v) break;
      accepted = v->file_value;
      if (c.kind == Kind::required_number) {
        w.*(c.required) = v->si;
      } else {
        w.*(c.optional) = v->si;
      }
      break;
    }
  }
}

/// A data row (split into `cells`; `closed` = no unterminated quote): its well goes to out.wells, or its
/// errors, each naming the line, the well and the column, to out.errors.
void read_row(const std::vector<const Column*>& header, const std::vector<std::string>& cells, bool closed,
              RowParser p, WellFile& out) {
  // The id first, so every message of the row can name the well.
  for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) {
    if (header[i]->kind == Kind::id) p.id = cells[i];
  }
  Well w{};
  w.line = p.line;
  if (!closed) {
    p.error("", "", "unterminated quote");
  } else if (cells.size() != header.size()) {
    p.error("", "",
            "expected " + std::to_string(header.size()) + " cells (one per header column), found " +
                std::to_string(cells.size()));
  } else {
    std::vector<std::optional<double>> accepted(header.size());
    for (std::size_t i = 0; i < header.size(); ++i) {
      const Column& c = *header[i];
      if (!cells[i].empty()) {
        read_cell(p, c, cells[i], w, accepted[i]);
      } else if (c.spec.required) {
        p.error(std::string(c.spec.name), "",
                "required value is empty (" + std::string(c.spec.meaning) + ")");
      }
    }
    unit_checks(p, w, header, accepted, cells);
    check_row(p, w);
  }
  if (p.errors.empty()) {
    out.wells.push_back(std::move(w));
  } else {
    out.errors.insert(out.errors.end(), p.errors.begin(), p.errors.end());
  }
}

}  // namespace

std::optional<double> Well::tau_pumped() const {
  if (t_p_s && t_f_s) return *t_p_s / *t_f_s;
  return std::nullopt;
}

const std::vector<ColumnSpec>& well_columns() {
  static const std::vector<ColumnSpec> specs = [] {
    std::vector<ColumnSpec> s;
    for (const auto& c : columns()) s.push_back(c.spec);
    return s;
  }();
  return specs;
}

WellFile parse_wells(std::string_view text, const std::string& name) {
  check_text(text, name);
  WellFile out;
  std::vector<std::string> cells;
  std::vector<const Column*> header;  // column of each cell position; empty until the header line
  bool have_header = false;
  Lines lines{text};
  for (std::string_view raw; lines.next(raw);) {
    const int line_no = lines.number;
    if (const std::size_t bad = json::invalid_utf8_at(raw); bad != std::string_view::npos) {
      // Text goes into JSON and messages verbatim: refuse it where it comes in (byte is 1-based).
      const std::string what = "invalid UTF-8 at byte " + std::to_string(bad + 1) + " of the line";
      if (!have_header) throw std::runtime_error(name + ":" + std::to_string(line_no) + ": " + what);
      RowParser bad_row{name, line_no, {}, {}};
      bad_row.error("", "", what + " (the well file must be UTF-8 text)");
      out.errors.insert(out.errors.end(), bad_row.errors.begin(), bad_row.errors.end());
      continue;
    }
    const std::string trimmed = trim(raw);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const bool closed = split_csv(raw, cells);
    if (have_header) {
      read_row(header, cells, closed, RowParser{name, line_no, {}, {}}, out);
      continue;
    }
    if (!closed) throw std::runtime_error(name + ":" + std::to_string(line_no) + ": unterminated quote");
    header = read_header(cells, name, line_no);
    have_header = true;
  }
  if (!have_header) throw std::runtime_error(no_header(text, name));
  check_duplicate_ids(out, name);
  if (out.wells.empty() && out.errors.empty())
    throw std::runtime_error(name + ": no wells (the file has a header line but no well rows)");
  return out;
}

WellFile read_wells(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw std::runtime_error(file.string() + ": is a directory, not a well file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open well file");
  // Bounded read: a device such as /dev/zero (or a wrong, huge file) must not grow without limit.
  std::string text;
  std::array<char, 65536> buf{};
  while (in.read(buf.data(), buf.size()) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_well_file_bytes) {
      throw std::runtime_error(file.string() + ": larger than " + std::to_string(max_well_file_bytes >> 20) +
                               " MiB, the limit for a well file (is it the right file?)");
    }
  }
  return parse_wells(text, file.string());
}

}  // namespace chanfrac::wells
