// Writing the assembled tables (assemble.hpp): the output, the full grid, the per-mesh tables.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "campaign/assemble.hpp"
#include "surrogate/table_io.hpp"

namespace chanfrac::campaign {

std::string shape_text(const surrogate::Axes& x) {
  std::vector<std::string> meshes;
  for (const auto& m : x.mesh) meshes.push_back(m.label);
  std::vector<double> e_gpa, tau;
  for (double e : x.modulus_Pa) e_gpa.push_back(e * 1e-9);
  for (double t : x.tau) tau.push_back(std::round(t * 1e4) / 1e4);
  return fmt::format(
      "[{}, {}, {}, {}, {}] = {} nodes: mesh {}; c {} kg/m^2; E {} GPa; tau {}; sigma {:g}-{:g} MPa",
      x.mesh.size(), x.concentration_kg_m2.size(), x.modulus_Pa.size(), x.tau.size(), x.stress_Pa.size(),
      x.size(), fmt::join(meshes, ", "), fmt::join(x.concentration_kg_m2, ", "), fmt::join(e_gpa, ", "),
      fmt::join(tau, ", "), x.stress_Pa.front() * 1e-6, x.stress_Pa.back() * 1e-6);
}

namespace {

/// Per mesh the main table lacks: trim_to_valid from the first [[priority]] restricted to that mesh, or,
/// if that finds no fully valid box (the mesh has no valid node at the priority's c, E, τ), from the mesh
/// alone. Files of meshes the main table holds, or with no valid node at all, are removed.
template <class Write>
std::vector<Assembly::PerMesh> write_per_mesh(const Plan& plan, const surrogate::Table& grid,
                                              const surrogate::Table& main, const Write& write) {
  std::vector<Assembly::PerMesh> out;
  for (const MeshClass& m : plan.meshes) {
    Assembly::PerMesh pm{.mesh = m.label, .file = plan.per_mesh_file(m.label), .written = false, .shape = {}};
    const bool in_main = main.axes.has_mesh(m.label);
    std::optional<surrogate::Table> r;
    if (in_main) {
      pm.shape = fmt::format("not written: {} holds {}", plan.output.string(), m.label);
    } else {
      Plan::Priority core = plan.priority.empty() ? Plan::Priority{} : plan.priority.front();
      core.mesh = {m.label};
      try {
        r = trim_to_valid(grid, &core);
      } catch (const std::runtime_error&) {
        try {
          core = Plan::Priority{};
          core.mesh = {m.label};
          r = trim_to_valid(grid, &core);
        } catch (const std::runtime_error& e) {
          pm.shape = fmt::format("not written: {}", e.what());
        }
      }
    }
    if (r) {
      write(pm.file, *r);
      pm.written = true;
      pm.shape = shape_text(r->axes);
    } else {
      std::filesystem::remove(pm.file);  // never leave a table of an older store under this name
    }
    out.push_back(std::move(pm));
  }
  return out;
}

}  // namespace

Assembly assemble_and_write(const Plan& plan, const Store& store) {
  Assembly a = assemble(plan, store);
  const auto write = [](const std::filesystem::path& file, const surrogate::Table& t) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    surrogate::write_table(file, t);
  };
  if (plan.trim_table) {
    if (!plan.output_grid.empty()) write(plan.output_grid, a.table);
    if (a.valid_nodes > 0) {
      // Throws if no fully valid sub-grid exists; per-mesh files are then left as they are, like plan.output.
      const surrogate::Table r =
          trim_to_valid(a.table, plan.priority.empty() ? nullptr : &plan.priority.front());
      write(plan.output, r);
      a.trimmed = shape_text(r.axes);
      if (!plan.output_per_mesh.empty()) a.per_mesh = write_per_mesh(plan, a.table, r, write);
    }
  } else {
    write(plan.output, a.table);
  }
  return a;
}

}  // namespace chanfrac::campaign
