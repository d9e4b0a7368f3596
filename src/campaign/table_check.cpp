// Table content checks: mesh rows against the catalogue, axes against the provenance plan.
#include "campaign/table_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "campaign/plan.hpp"
#include "model/mesh.hpp"
#include "surrogate/table_io.hpp"

namespace chanfrac::campaign {
namespace {

bool close_rel(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

bool matches(const surrogate::Mesh& m, const MeshReading& r) {
  constexpr double tol = 0.02;
  return close_rel(m.d_min_m, r.d_min_m, tol) && close_rel(m.d_max_m, r.d_max_m, tol);
}

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& where,
                         const std::string& what) {
  throw surrogate::TableError(fmt::format("{}: {}: {}", file.string(), where, what));
}

void check_catalogue(const surrogate::Table& t, const std::filesystem::path& file) {
  std::string reading;  // the reading of the first catalogued row
  for (std::size_t i = 0; i < t.axes.mesh.size(); ++i) {
    const surrogate::Mesh& m = t.axes.mesh[i];
    MeshReading pr{}, sd{};
    if (!catalogue_readings(m.label, pr, sd)) continue;
    const char* mine = matches(m, pr) ? pr.reading : matches(m, sd) ? sd.reading : nullptr;
    if (mine == nullptr) {
      refuse(file, "/axes/mesh_label",
             fmt::format("row {} is labelled '{}' but holds diameters {:g}-{:g} mm; the catalogue's '{}' is "
                         "{:g}-{:g} mm ({}) or {:g}-{:g} mm ({}) (labels swapped or sizes altered?)",
                         i, m.label, m.d_min_m * 1e3, m.d_max_m * 1e3, m.label, pr.d_min_m * 1e3,
                         pr.d_max_m * 1e3, pr.reading, sd.d_min_m * 1e3, sd.d_max_m * 1e3, sd.reading));
    }
    if (!reading.empty() && reading != mine) {
      refuse(file, "/axes/mesh_label",
             fmt::format("row {} '{}' holds {} diameters but an earlier row holds {} ones", i, m.label, mine,
                         reading));
    }
    reading = mine;
  }
}

template <class V>
void check_values(const std::filesystem::path& file, const char* dataset, const std::vector<double>& table,
                  const std::vector<double>& plan, double rel, V&& show) {
  for (std::size_t i = 0; i < table.size(); ++i) {
    bool found = false;
    for (double p : plan) found = found || close_rel(table[i], p, rel);
    if (!found) {
      refuse(file, dataset,
             fmt::format("value [{}] = {} is not on the provenance plan's axis ({})", i, show(table[i]),
                         fmt::join(plan, ", ")));
    }
  }
}

void check_plan(const surrogate::Table& t, const std::filesystem::path& file) {
  Plan plan;
  try {
    plan = parse_plan(t.provenance.plan_text, file.string() + " (provenance plan)");
  } catch (const std::exception&) {
    return;  // not a campaign plan: nothing to compare with
  }
  for (std::size_t i = 0; i < t.axes.mesh.size(); ++i) {
    const surrogate::Mesh& m = t.axes.mesh[i];
    bool found = false;
    for (const MeshClass& c : plan.meshes)
      found = found || (c.label == m.label && close_rel(c.d_min_m, m.d_min_m, 1e-9) &&
                        close_rel(c.d_max_m, m.d_max_m, 1e-9));
    if (!found)
      refuse(file, "/axes/mesh_label",
             fmt::format("row {} '{}' ({:g}-{:g} mm) is not one of the provenance plan's meshes", i, m.label,
                         m.d_min_m * 1e3, m.d_max_m * 1e3));
  }
  const auto same = [](double v) { return fmt::format("{}", v); };
  check_values(file, "/axes/concentration", t.axes.concentration_kg_m2, plan.concentration_kg_m2, 1e-9, same);
  check_values(file, "/axes/modulus", t.axes.modulus_Pa, plan.modulus_Pa, 1e-9, same);
  check_values(file, "/axes/stress", t.axes.stress_Pa, plan.stages_Pa, 1e-9, same);
  check_values(file, "/axes/tau", t.axes.tau, plan.tau, 0.1, same);
  if (!t.conventional) return;
  if (plan.conventional_tau.empty())
    refuse(file, "/conventional", "the provenance plan has no [conventional] section");
  // A uniform layer's τ is the plan's (it only sets the layer's mass).
  check_values(file, "/conventional/tau", t.conventional->axes.tau, plan.conventional_tau, 1e-9, same);
}

}  // namespace

bool catalogue_readings(const std::string& label, MeshReading& paper_radius, MeshReading& sieve_diameter) {
  if (!model::is_proppant_mesh(label)) return false;
  const model::ProppantMesh& m = model::proppant_mesh(label);
  // The catalogue (model/mesh.hpp) holds the sieve sizes; a "paper-radius" table's rows hold the DEM grains'
  // diameters (the paper's Table 2 numbers read as radii), a "sieve-diameter" one the sieve sizes.
  const model::GrainDiameters pr = model::dem_grain_diameters(m, model::GrainSize::paper_radius);
  paper_radius = {"paper-radius", pr.d_min_m, pr.d_max_m};
  sieve_diameter = {"sieve-diameter", m.d_min_m(), m.d_max_m()};
  return true;
}

void check_table_content(const surrogate::Table& table, const std::filesystem::path& file) {
  check_catalogue(table, file);
  check_plan(table, file);
}

surrogate::Table read_checked_table(const std::filesystem::path& file) {
  surrogate::Table t = surrogate::read_table(file);
  check_table_content(t, file);
  return t;
}

}  // namespace chanfrac::campaign
