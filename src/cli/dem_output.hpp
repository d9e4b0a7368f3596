#pragma once
// What the `dem` subcommands (cmd_dem_*.cpp) write alike: edge units, the per-stage VTK snapshots, the
// JSON summary file and the pack and time-step fields every summary carries, so each is written once.
#include <fmt/core.h>
#include <fmt/os.h>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>

#include "dem_engine/vtk.hpp"
#include "json/document.hpp"

namespace chanfrac::cli {

inline double mm(double m) { return m * 1e3; }
inline double mpa(double pa) { return pa * 1e-6; }
inline double gpa(double pa) { return pa * 1e-9; }

/// particles_NNN.vtk and bonds_NNN.vtk (NNN = `index`, three digits) of `world` in `dir`.
inline void write_vtk_snapshot(const dem::World& world, const std::filesystem::path& dir, std::size_t index) {
  dem::write_vtk_particles(world, (dir / fmt::format("particles_{:03d}.vtk", index)).string());
  dem::write_vtk_bonds(world, (dir / fmt::format("bonds_{:03d}.vtk", index)).string());
}

/// A summary's pack fields: the target and the reached solid fraction, and whether the pack converged.
inline void put_pack(nlohmann::ordered_json& doc, double target_solid_fraction, double pack_solid_fraction,
                     bool converged) {
  doc["target_solid_fraction"] = json::number(target_solid_fraction);
  doc["pack_solid_fraction"] = json::number(pack_solid_fraction);
  doc["pack_converged"] = converged;
}

/// A summary's time step [s] and the largest density-scaling factor.
inline void put_timestep(nlohmann::ordered_json& doc, double timestep, double max_density_scale) {
  doc["timestep_s"] = json::number(timestep);
  doc["max_density_scale"] = json::number(max_density_scale);
}

/// `doc` (json::dump) into `file`.
inline void write_json_file(const std::filesystem::path& file, const nlohmann::ordered_json& doc) {
  auto f = fmt::output_file(file.string());
  f.print("{}", json::dump(doc));
}

}  // namespace chanfrac::cli
