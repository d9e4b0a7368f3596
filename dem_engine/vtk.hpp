// VTK snapshots for ParaView (legacy ASCII polydata, *.vtk).
#pragma once

#include <string>

#include "dem_engine/rock_face.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {

/// Writes the particles as points with point data radius, velocity, spin, material, displacement,
/// flags to `path` (legacy VTK POLYDATA). Throws std::invalid_argument if the file cannot be written.
void write_vtk_particles(const World& world, const std::string& path);

/// Writes every bond (intact and broken) as a line between the two particle centres (periodic image
/// resolved: the line ends at A + branch) with cell data state (0 intact, 1 tension, 2 shear),
/// normal force and peak stresses.
void write_vtk_bonds(const World& world, const std::string& path);

/// Writes the two fracture faces of a half-space rock (rock_face.hpp) as quad surface meshes over the
/// cell, (n + 1)² points per face (the periodic edge repeated so the mesh covers the whole cell), with
/// point data displacement (u, into the rock), pressure (of the last face update) and face (0 bottom,
/// 1 top).
void write_vtk_faces(const FractureFaces& faces, const std::string& path);

}  // namespace chanfrac::dem
