#pragma once
// Checks of a response table's content against what it claims to be (issue 19, item 2): the mesh rows
// against the proppant catalogue, and the axes against the campaign plan in its provenance. The checksums
// (surrogate/table_io.hpp) catch a corrupted file; these catch a consistent file with wrong content:
// swapped mesh labels, axes that do not belong to the plan that is said to have made them.
#include <filesystem>
#include <string>

#include "surrogate/table.hpp"

namespace chanfrac::campaign {

/// A mesh row's diameters under one grain-size reading.
struct MeshReading {
  const char* reading;  ///< "paper-radius" or "sieve-diameter"
  double d_min_m;
  double d_max_m;
};

/// The diameters a table row labelled `label` holds under each reading, from the proppant catalogue
/// (model/mesh.hpp, DESIGN.md §3): "paper-radius" the DEM grains of the paper's Table 2 numbers read as
/// radii (model::dem_grain_diameters), "sieve-diameter" the sieve sizes. False for a label the catalogue
/// does not know (a plan's own mesh). The one place that maps the catalogue onto table rows.
bool catalogue_readings(const std::string& label, MeshReading& paper_radius, MeshReading& sieve_diameter);

/// Throws surrogate::TableError "<file>: /axes/...: ..." when
///  - a row whose label is in the catalogue holds other diameters than the catalogue's under either
///    reading (2 % tolerance: the paper's 0.21 mm against the sieve's 0.212 mm), or the rows do not all
///    use the same reading;
///  - the provenance plan text is a campaign plan (parse_plan accepts it) and a mesh row is not one of the
///    plan's meshes with its diameters, or a concentration, modulus or stress value is not one of the
///    plan's (relative 1e-9), or a τ value is not within 10 % of one of the plan's nominal τ (the table
///    holds the cells' actual τ), or the table has a conventional grid (schema 3) and the plan no
///    [conventional] section or a /conventional/tau value not among its tau (relative 1e-9). A provenance
///    that is not a plan (hand-made or synthetic tables) is not checked against one.
void check_table_content(const surrogate::Table& table, const std::filesystem::path& file);

/// surrogate::read_table followed by check_table_content: what every command that uses a table calls.
surrogate::Table read_checked_table(const std::filesystem::path& file);

}  // namespace chanfrac::campaign
