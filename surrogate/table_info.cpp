// Table summary and its JSON (table_info.hpp).
#include "surrogate/table_info.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "json/document.hpp"
#include "model/units.hpp"

namespace chanfrac::surrogate {

FieldDisplay field_display(Field f) {
  const std::string u = field_units(f);
  if (u == "m") return {"mm", 1.0 / units::mm};
  return {u, 1.0};
}

Summary summarise(const Table& t) {
  Summary s;
  s.nodes = t.axes.size();
  s.seeds_min = std::numeric_limits<int>::max();
  s.seeds_max = std::numeric_limits<int>::min();
  for (std::size_t k = 0; k < s.nodes; ++k) {
    if (!t.valid[k]) continue;
    ++s.valid;
    s.seeds_min = std::min(s.seeds_min, t.seeds[k]);
    s.seeds_max = std::max(s.seeds_max, t.seeds[k]);
    s.seeds_total += t.seeds[k];
  }
  if (s.valid == 0) s.seeds_min = s.seeds_max = 0;
  for (std::size_t k = 0; k < s.nodes; ++k) s.closed += t.is_closed(k) ? 1 : 0;
  s.seeds_stored = t.per_seed.count();
  if (t.conventional) {
    s.conventional_nodes = t.conventional->axes.size();
    for (std::size_t k = 0; k < s.conventional_nodes; ++k) {
      s.conventional_valid += t.conventional->valid[k];
      s.conventional_closed += t.conventional->closed[k];
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < field_count; ++i) {
    const auto f = static_cast<Field>(i);
    const double scale = field_display(f).per_si;
    FieldStats st{f, nan, nan, nan};
    for (std::size_t k = 0; k < s.nodes; ++k) {
      if (!t.valid[k]) continue;
      const double v = t.values[i][k] * scale;
      const double sp = t.spread[i][k] * scale;
      st.min = std::isnan(st.min) ? v : std::min(st.min, v);
      st.max = std::isnan(st.max) ? v : std::max(st.max, v);
      st.spread_max = std::isnan(st.spread_max) ? sp : std::max(st.spread_max, sp);
    }
    s.fields.push_back(st);
  }
  return s;
}

std::vector<AxisView> numeric_axes(const Axes& a) {
  const auto scaled = [](const std::vector<double>& v, double per_si) {
    std::vector<double> out;
    for (double x : v) out.push_back(x * per_si);
    return out;
  };
  return {{"concentration_kg_m2", "concentration", "kg/m^2", a.concentration_kg_m2},
          {"modulus_GPa", "modulus E", "GPa", scaled(a.modulus_Pa, 1.0 / units::GPa)},
          {"tau", "tau", "", a.tau},
          {"stress_MPa", "stress sigma", "MPa", scaled(a.stress_Pa, 1.0 / units::MPa)}};
}

std::string table_info_json(const std::string& file, const Table& t, const Summary& s) {
  using json = nlohmann::ordered_json;
  using chanfrac::json::number;
  const Axes& a = t.axes;
  const Provenance& p = t.provenance;
  json doc = chanfrac::json::document(table_info_schema_version);
  doc["file"] = file;
  doc["table_schema_version"] = p.schema_version;
  doc["generator_version"] = p.generator_version;
  doc["git_commit"] = p.git_commit;
  doc["created_utc"] = p.created_utc;
  doc["rock_model"] = p.rock_model;
  doc["geometry"] = p.geometry;
  doc["grain_size"] = p.grain_size;
  doc["initial_pillar_height_mm"] = number(units::mm_from_m(p.initial_pillar_height_m));
  doc["initial_pillar_height_source"] = p.initial_pillar_height_source;
  doc["plan"] = p.plan_text;
  const auto shape = a.shape();
  doc["shape"] = json(std::vector<std::size_t>(shape.begin(), shape.end()));
  json mesh = json::array();
  for (const Mesh& m : a.mesh) {
    mesh.push_back({{"label", m.label},
                    {"d_min_mm", number(units::mm_from_m(m.d_min_m))},
                    {"d_max_mm", number(units::mm_from_m(m.d_max_m))},
                    {"d_ave_mm", number(units::mm_from_m(m.d_ave_m))}});
  }
  json axes = {{"mesh", std::move(mesh)}};
  for (const AxisView& v : numeric_axes(a)) {
    json values = json::array();
    for (double x : v.values) values.push_back(number(x));
    axes[v.key] = std::move(values);
  }
  doc["axes"] = std::move(axes);
  doc["nodes"] = s.nodes;
  doc["valid_nodes"] = s.valid;
  doc["valid_fraction"] = number(s.nodes ? static_cast<double>(s.valid) / static_cast<double>(s.nodes) : 0.0);
  doc["closed_nodes"] = s.closed;
  doc["seeds"] = {{"min", s.seeds_min},
                  {"max", s.seeds_max},
                  {"total", s.seeds_total},
                  {"stored_per_seed", s.seeds_stored}};
  if (t.conventional) {
    json tau = json::array();
    for (double x : t.conventional->axes.tau) tau.push_back(number(x));
    doc["conventional"] = {{"tau", std::move(tau)},
                           {"nodes", s.conventional_nodes},
                           {"valid_nodes", s.conventional_valid},
                           {"closed_nodes", s.conventional_closed}};
  } else {
    doc["conventional"] = nullptr;
  }
  json fields = json::array();
  for (const FieldStats& f : s.fields) {
    fields.push_back({{"name", field_name(f.field)},
                      {"units", field_display(f.field).units},
                      {"min", number(f.min)},
                      {"max", number(f.max)},
                      {"spread_max", number(f.spread_max)}});
  }
  doc["fields"] = std::move(fields);
  return chanfrac::json::dump(doc);
}

}  // namespace chanfrac::surrogate
