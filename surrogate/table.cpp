// Response-table model: flat indexing, field names/units, allocation and validation.
#include "surrogate/table.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace chanfrac::surrogate {

namespace {

struct FieldInfo {
  const char* name;
  const char* units;
};

constexpr std::array<FieldInfo, field_count> field_info{{
    {"porosity", "1"},
    {"channel_aperture", "m"},
    {"pillar_aperture", "m"},
    {"pillar_height", "m"},
    {"pillar_radius", "m"},
    {"tensile_failures", "1"},
    {"shear_failures", "1"},
    {"initial_bonds", "1"},
}};

std::size_t field_slot(Field f) {
  const auto i = static_cast<std::size_t>(f);
  if (i >= field_count)
    throw std::invalid_argument("surrogate: field id " + std::to_string(i) + " out of range");
  return i;
}

void check_increasing(const std::vector<double>& v, const char* axis) {
  if (v.empty()) throw std::invalid_argument(std::string("table axis ") + axis + " is empty");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw std::invalid_argument(std::string("table axis ") + axis + "[" + std::to_string(i) +
                                  "] is not finite");
    }
    if (i > 0 && !(v[i] > v[i - 1])) {
      throw std::invalid_argument(std::string("table axis ") + axis +
                                  " is not strictly increasing at index " + std::to_string(i) + " (" +
                                  std::to_string(v[i - 1]) + " then " + std::to_string(v[i]) + ")");
    }
  }
}

/// Shortest round-trip text of a number ("0.3", "-0", "1e-06", "nan").
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

void check_node_value(const Axes& a, std::size_t k, const std::string& name, double v, const char* allowed,
                      bool ok) {
  if (std::isfinite(v) && ok) return;
  std::string msg = "table field ";  // appended piecewise (GCC 12 -Wrestrict, see node_text)
  msg += name;
  msg += " = ";
  msg += num(v);
  msg += " at valid node ";
  msg += node_text(a, k);
  msg += std::isfinite(v) ? " is outside the allowed range " : ": non-finite value (allowed ";
  msg += allowed;
  if (!std::isfinite(v)) msg += ")";
  throw std::invalid_argument(msg);
}

}  // namespace

namespace {

void check_size(const char* what, std::size_t have, std::size_t need) {
  if (have != need) {
    throw std::invalid_argument(std::string("table ") + what + " has " + std::to_string(have) +
                                " entries, axes need " + std::to_string(need));
  }
}

/// Sizes of the schema-3 parts: the closed mask (empty allowed), per-seed values, conventional grid.
void check_schema3_sizes(const Table& t) {
  const std::size_t n = t.axes.size(), ns = t.per_seed.count();
  if (!t.closed.empty()) check_size("mask 'closed'", t.closed.size(), n);
  if (ns > 0) {
    for (std::size_t f = 0; f < field_count; ++f)
      check_size((std::string("per-seed field ") + field_info[f].name).c_str(), t.per_seed.values[f].size(),
                 n * ns);
    check_size("per-seed 'state'", t.per_seed.state.size(), n * ns);
  }
  if (!t.conventional) return;
  const ConventionalGrid& c = *t.conventional;
  const Axes& a = t.axes;
  const Axes& ca = c.axes;
  const bool same = ca.concentration_kg_m2 == a.concentration_kg_m2 && ca.modulus_Pa == a.modulus_Pa &&
                    ca.stress_Pa == a.stress_Pa && ca.mesh.size() == a.mesh.size();
  if (!same)
    throw std::invalid_argument(
        "table conventional grid: its mesh, c, E and sigma axes differ from the table's");
  for (std::size_t i = 0; i < a.mesh.size(); ++i) {
    if (ca.mesh[i].label != a.mesh[i].label)
      throw std::invalid_argument("table conventional grid: mesh '" + ca.mesh[i].label +
                                  "' where the table has '" + a.mesh[i].label + "'");
  }
  if (ca.tau.empty()) throw std::invalid_argument("table axis conventional tau is empty");
  check_increasing(ca.tau, "conventional tau");
  const std::size_t m = ca.size();
  for (const auto* v : {&c.porosity, &c.thickness, &c.porosity_spread, &c.thickness_spread})
    check_size("conventional field", v->size(), m);
  check_size("conventional 'valid'", c.valid.size(), m);
  check_size("conventional 'closed'", c.closed.size(), m);
  check_size("conventional 'seeds'", c.seeds.size(), m);
  check_size("conventional per-seed porosity", c.seed_porosity.size(), m * ns);
  check_size("conventional per-seed thickness", c.seed_thickness.size(), m * ns);
  check_size("conventional per-seed state", c.seed_state.size(), m * ns);
  for (std::size_t k = 0; k < m; ++k) {
    if (c.valid[k] && c.closed[k]) check_node_value(ca, k, "conventional closed", 1, "not also valid", false);
  }
}

}  // namespace

const char* field_allowed(Field f) {
  switch (f) {
    case Field::porosity:
      return "(0, 1)";
    case Field::channel_aperture:
      return "(0, inf)";
    default:
      return "[0, inf)";
  }
}

bool field_value_allowed(Field f, double v) {
  switch (f) {
    case Field::porosity:
      return v > 0.0 && v < 1.0;
    case Field::channel_aperture:
      return v > 0.0;
    default:
      return v >= 0.0;
  }
}

std::string node_text(const Axes& a, std::size_t flat) {
  const auto shape = a.shape();
  std::array<std::size_t, 5> i{};
  std::size_t rest = flat;
  for (std::size_t d = 5; d-- > 0;) {
    i[d] = shape[d] == 0 ? 0 : rest % shape[d];
    rest = shape[d] == 0 ? 0 : rest / shape[d];
  }
  // Appended piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string&&.
  std::string s = "[";
  for (std::size_t d = 0; d < 5; ++d) {
    if (d > 0) s += ", ";
    s += std::to_string(i[d]);
  }
  s += "]";
  if (flat >= a.size()) return s;
  s += " (mesh ";
  s += a.mesh[i[0]].label;
  s += ", c ";
  s += num(a.concentration_kg_m2[i[1]]);
  s += " kg/m^2, E ";
  s += num(a.modulus_Pa[i[2]] * 1e-9);
  s += " GPa, tau ";
  s += num(a.tau[i[3]]);
  s += ", sigma ";
  s += num(a.stress_Pa[i[4]] * 1e-6);
  s += " MPa)";
  return s;
}

bool Axes::has_mesh(const std::string& label) const {
  return std::any_of(mesh.begin(), mesh.end(), [&label](const Mesh& m) { return m.label == label; });
}

std::string mesh_file_tag(const std::string& label) {
  std::string tag = label;
  std::replace(tag.begin(), tag.end(), '/', '-');
  return tag;
}

std::filesystem::path sibling_table(const std::filesystem::path& table, const std::string& tag) {
  return table.parent_path() / (table.stem().string() + "-" + tag + table.extension().string());
}

std::size_t Axes::size() const {
  const auto s = shape();
  return s[0] * s[1] * s[2] * s[3] * s[4];
}

std::size_t Axes::index(std::size_t im, std::size_t ic, std::size_t ie, std::size_t it,
                        std::size_t is) const {
  return (((im * concentration_kg_m2.size() + ic) * modulus_Pa.size() + ie) * tau.size() + it) *
             stress_Pa.size() +
         is;
}

const char* field_name(Field f) { return field_info[field_slot(f)].name; }
const char* field_units(Field f) { return field_info[field_slot(f)].units; }

Field field_from_name(const std::string& name) {
  std::string valid;
  for (std::size_t i = 0; i < field_count; ++i) {
    if (name == field_info[i].name) return static_cast<Field>(i);
    valid += (i ? ", " : "") + std::string(field_info[i].name);
  }
  throw std::invalid_argument("unknown table field '" + name + "' (valid: " + valid + ")");
}

Table Table::allocate(Axes axes) {
  Table t;
  t.axes = std::move(axes);
  const std::size_t n = t.axes.size();
  for (std::size_t i = 0; i < field_count; ++i) {
    t.values[i].assign(n, std::numeric_limits<double>::quiet_NaN());
    t.spread[i].assign(n, 0.0);
  }
  t.valid.assign(n, 0);
  t.seeds.assign(n, 0);
  t.closed.assign(n, 0);
  return t;
}

bool Table::has_closed() const {
  return std::any_of(closed.begin(), closed.end(), [](unsigned char c) { return c != 0; });
}

void validate(const Table& t) {
  const Axes& a = t.axes;
  if (a.mesh.empty()) throw std::invalid_argument("table axis mesh is empty");
  std::vector<double> d_ave;
  for (std::size_t i = 0; i < a.mesh.size(); ++i) {
    const Mesh& m = a.mesh[i];
    if (m.label.empty())
      throw std::invalid_argument("table axis mesh[" + std::to_string(i) + "] has no label");
    if (!(m.d_min_m > 0.0 && m.d_min_m <= m.d_ave_m && m.d_ave_m <= m.d_max_m && std::isfinite(m.d_max_m))) {
      throw std::invalid_argument("table axis mesh[" + std::to_string(i) + "] '" + m.label +
                                  "' needs 0 < d_min <= d_ave <= d_max (finite)");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (a.mesh[j].label == m.label) {
        throw std::invalid_argument("table axis mesh has the label '" + m.label + "' twice");
      }
    }
    d_ave.push_back(m.d_ave_m);
  }
  check_increasing(d_ave, "mesh_d_ave");
  check_increasing(a.concentration_kg_m2, "concentration");
  check_increasing(a.modulus_Pa, "modulus");
  check_increasing(a.tau, "tau");
  check_increasing(a.stress_Pa, "stress");

  const std::size_t n = a.size();
  if (t.valid.size() != n) {
    throw std::invalid_argument("table mask 'valid' has " + std::to_string(t.valid.size()) +
                                " entries, axes need " + std::to_string(n));
  }
  if (t.seeds.size() != n) {
    throw std::invalid_argument("table 'seeds' has " + std::to_string(t.seeds.size()) +
                                " entries, axes need " + std::to_string(n));
  }
  for (std::size_t fi = 0; fi < field_count; ++fi) {
    const char* name = field_info[fi].name;
    if (t.values[fi].size() != n || t.spread[fi].size() != n) {
      throw std::invalid_argument(
          std::string("table field ") + name + " has " + std::to_string(t.values[fi].size()) +
          " values and " + std::to_string(t.spread[fi].size()) + " spreads, axes need " + std::to_string(n));
    }
  }
  check_schema3_sizes(t);
  for (std::size_t k = 0; k < n; ++k) {
    if (t.is_closed(k) && t.valid[k]) check_node_value(a, k, "closed", 1, "not also valid", false);
    if (!t.valid[k]) continue;
    for (std::size_t fi = 0; fi < field_count; ++fi) {
      check_node_value(a, k, field_info[fi].name, t.values[fi][k], "finite", true);
      check_node_value(a, k, std::string(field_info[fi].name) + "_spread", t.spread[fi][k], "finite", true);
    }
  }
}

void validate_response(const Table& t) {
  validate(t);
  const Axes& a = t.axes;
  const std::size_t n = a.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!t.valid[k]) continue;
    for (std::size_t fi = 0; fi < field_count; ++fi) {
      const auto f = static_cast<Field>(fi);
      check_node_value(a, k, field_info[fi].name, t.values[fi][k], field_allowed(f),
                       field_value_allowed(f, t.values[fi][k]));
      const double s = t.spread[fi][k];
      check_node_value(a, k, std::string(field_info[fi].name) + "_spread", s, "[0, inf)", s >= 0.0);
    }
    if (t.seeds[k] < 1) check_node_value(a, k, "seeds", t.seeds[k], ">= 1", false);
  }
  if (!t.conventional) return;
  const ConventionalGrid& c = *t.conventional;
  for (std::size_t k = 0; k < c.valid.size(); ++k) {
    if (!c.valid[k]) continue;
    const double phi = c.porosity[k], w = c.thickness[k];
    check_node_value(c.axes, k, "conventional porosity", phi, "(0, 1)", phi > 0.0 && phi < 1.0);
    check_node_value(c.axes, k, "conventional thickness", w, "(0, inf)", w > 0.0 && std::isfinite(w));
    for (const double sp : {c.porosity_spread[k], c.thickness_spread[k]})
      check_node_value(c.axes, k, "conventional spread", sp, "[0, inf)", sp >= 0.0 && std::isfinite(sp));
  }
}

}  // namespace chanfrac::surrogate
