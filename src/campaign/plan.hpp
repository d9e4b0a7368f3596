#pragma once
// A campaign plan (DESIGN.md §8): the axes of the response table, the DEM resolution settings, the seeds
// and where the store and the table go. Read from TOML; see data/plans/default.toml for a full example.
//
//   name = "default"                        # [A-Za-z0-9_.-]+
//   output = "data/tables/default.h5"       # table file; relative paths are relative to the working dir
//   store = "data/campaign/default"         # one file per finished point
//   rock_model = "..."                      # provenance strings copied into the table
//   geometry = "..."
//   grain_size = "paper-radius"             # optional: DEM grain size of the catalogue meshes
//   (model/mesh.hpp):
//                                           #   "paper-radius" (default; Table 2's numbers as radii, grains
//                                           #   twice the sieve size) or "sieve-diameter"
//   [meshes."20/40"]                        # optional: the DEM grain range per mesh, radius_min_mm/
//   radius_min_mm = 0.42                    #   radius_max_mm or diameter_min_mm/diameter_max_mm; must be a
//   radius_max_mm = 0.84                    #   catalogue mesh and agree with grain_size (absent: from it)
//   [axes]
//   mesh = ["40/70", "30/50", "20/40"]      # labels from the catalogue, d_ave strictly increasing
//   concentration_kg_m2 = [6, 8, 10]        # (0, 20]
//   modulus_GPa = [16, 24, 32, 40]          # (0, 200]
//   tau = [0.03, 0.1, ...]                  # (0, π/(4−π) ≈ 3.66), strictly increasing
//   stress_MPa = { start = 2.5, step = 2.5, max = 60 }   # or an explicit list; (0, 200], increasing
//   seeds = 2                               # a count (seeds 1..n) or an explicit list of integers ≥ 0
//   materials = "../materials/paper.mat"    # optional; relative to the plan file (this default)
//   max_memory_GB = 8                       # optional: refuse points estimated to need more (0, 1e6]
//   trim_table = true                       # optional: output holds only axis values with valid nodes
//   output_grid = "data/tables/x-grid.h5"   # optional with trim_table: the full grid with its mask
//   output_per_mesh = "data/tables/x-{mesh}.h5"  # optional with trim_table: per mesh the output lacks,
//                                           #   a fully valid sub-grid that holds it ({mesh} → the label
//                                           #   with '/' as '-', e.g. x-20-40.h5); must be the output's
//                                           #   name with -{mesh} added (design looks for it there)
//   [conventional]                          # optional: the conventional reference (DESIGN.md §10), per
//   tau = [1.0]                             #   (mesh, c, E, seed) and each tau here a uniform proppant layer
//                                           #   (cell.layout = "uniform") holding the channel cell's proppant
//                                           #   c tau/(1+tau) per fracture area, same faces and stages
//   [[priority]]                            # optional, repeatable: points matching all the lists given
//   mesh = ["30/50"]                        #   run first, in the order of the [[priority]] tables
//   modulus_GPa = [32, 40]                  #   (keys: mesh, concentration_kg_m2, modulus_GPa, tau;
//                                           #   values must be on the axes); the table does not change
//   [resolution.rock]                       # DEM settings handed to the point runner by name: the keys
//   radius_mm = 0.5                         #   of `chanfrac dem cell` configs (dem_engine/
//                                           #   channel_cell_config.hpp), flattened ("rock.radius_mm")
//
// Every validation error is a std::invalid_argument whose message names the file, the key, the value and
// the allowed range, e.g. "ci.toml:12: axes.tau[1] = 4 is outside the allowed range (0, 3.6598)".
#include <cstdint>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/point.hpp"
#include "model/mesh.hpp"

namespace chanfrac::campaign {

/// Largest time ratio a square cell can hold: τ = π(r/l)²/(1 − π(r/l)²) at r/l = 1/2 (DESIGN.md §4, Eq. 5).
inline constexpr double tau_limit = std::numbers::pi / (4.0 - std::numbers::pi);
/// Upper bound accepted for a closure-stress stage [MPa] (the default plan stops at 60, v2 at 160).
inline constexpr double max_stage_MPa = 200.0;
/// Accepted ranges of the other numeric axes (edge units, as written in the plan).
inline constexpr double max_concentration_kg_m2 = 20.0;
inline constexpr double max_modulus_GPa = 200.0;

/// A proppant size class with its DEM grain diameter range [m] (catalogue mesh under the plan's reading).
struct MeshClass {
  std::string label;  ///< e.g. "20/40"
  double d_min_m = 0;
  double d_max_m = 0;
  double d_ave_m() const { return 0.5 * (d_min_m + d_max_m); }
};

struct Plan {
  std::string source;  ///< file name used in messages
  std::string text;    ///< the plan, verbatim (copied into the table's provenance)
  std::string name;
  std::filesystem::path output;  ///< table file
  std::filesystem::path store;   ///< store directory
  std::string rock_model;
  std::string geometry;
  model::GrainSize grain_size = model::GrainSize::paper_radius;  ///< DEM grain-size reading
  std::vector<MeshClass> meshes;  ///< the mesh axis (DEM grain diameters), d_ave strictly increasing
  std::vector<double> concentration_kg_m2;
  std::vector<double> modulus_Pa;
  std::vector<double> tau;        ///< nominal τ values, strictly increasing
  std::vector<double> stages_Pa;  ///< closure-stress stages, strictly increasing
  std::vector<std::uint64_t> seeds;
  /// [conventional] tau: the τ whose channel-cell proppant each conventional reference layer holds
  /// (empty: no conventional points), strictly increasing.
  std::vector<double> conventional_tau;
  std::map<std::string, dem::ConfigValue> resolution;  ///< flattened names ("rock.radius_mm")
  bool trim_table = false;                             ///< write output trimmed to the valid axis values
  std::filesystem::path output_grid;  ///< with trim_table: also the full plan grid (mask) here
  /// With trim_table: a pattern holding "{mesh}"; per mesh a fully valid sub-grid that holds it
  /// (per_mesh_file).
  std::string output_per_mesh;
  /// output_per_mesh with "{mesh}" replaced by the label, '/' written as '-' ("20/40" → "20-40").
  std::filesystem::path per_mesh_file(const std::string& mesh_label) const;
  std::filesystem::path materials;  ///< material file (rock, proppant), resolved against the plan's folder
  /// Plan key max_memory_GB (optional, default 8): the channel-cell runner refuses the plan when any
  /// point's estimated memory exceeds it (dem_engine/resource_estimate.hpp). Not part of a point's identity.
  double max_memory_GB = 8.0;

  /// A [[priority]] table: empty lists match every value of that axis.
  struct Priority {
    std::vector<std::string> mesh;
    std::vector<double> concentration_kg_m2;
    std::vector<double> modulus_Pa;
    std::vector<double> tau;
    bool matches(const PointSpec& p) const;
  };
  std::vector<Priority> priority;
  /// Run rank of a point: index of the first [[priority]] it matches, priority.size() if none.
  std::size_t priority_rank(const PointSpec& p) const;

  /// Number of channel-cell points = meshes × concentrations × moduli × τ × seeds.
  std::size_t point_count() const;
  /// Number of conventional reference points = meshes × concentrations × moduli × conventional τ × seeds.
  std::size_t conventional_point_count() const;
  /// Every point of the plan, expand(plan).size(): the channel-cell and the conventional ones. The count
  /// `campaign run`, `status` and `list` report.
  std::size_t total_point_count() const { return point_count() + conventional_point_count(); }
};

/// Parse and validate plan text; `source` names the file in messages.
Plan parse_plan(std::string_view text, const std::string& source);
/// Read a plan file (throws std::invalid_argument if it cannot be read or is invalid).
Plan load_plan(const std::filesystem::path& file);

/// All points of the plan in table order (mesh, concentration, E, τ, seed; last fastest): the
/// point_count() channel-cell points, then the conventional_point_count() conventional ones (τ from
/// conventional_tau, resolution with cell.layout = "uniform", key prefixed "u"). Throws
/// std::invalid_argument if two points share a key.
std::vector<PointSpec> expand(const Plan& plan);

}  // namespace chanfrac::campaign
