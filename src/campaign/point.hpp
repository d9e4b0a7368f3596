#pragma once
// One campaign point: a channel-cell DEM run at fixed (mesh, concentration, E, τ, seed), loaded through
// the closure-stress stages (DESIGN.md §5, §8). The campaign expands a plan into PointSpecs, runs them
// with a PointRunner and assembles the StageRecords into the response table.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dem_engine/channel_cell_config.hpp"

namespace chanfrac::campaign {

/// Revision of the DEM model behind a point, part of its spec hash, so a stored point computed by code
/// whose results differ on purpose is "foreign" and recomputed instead of mixed into a table.
/// Bump it with every deliberate change of the channel cell's numerics; say what changed:
///   1  up to 2026-12-16 10:50 UTC
///   2  density scale of the channel cell never lowered between stages (loose rock grains stay stable)
inline constexpr int point_model_revision = 2;

struct PointSpec {
  std::string mesh;                 ///< label, e.g. "20/40"
  double d_min_m = 0, d_max_m = 0;  ///< proppant diameter range of the mesh
  double concentration_kg_m2 = 0;
  double modulus_Pa = 0;  ///< target rock E
  double tau = 0;         ///< nominal τ from the plan
  std::uint64_t seed = 0;
  std::vector<double> stages_Pa;  ///< closure stresses at which to record, increasing
  /// DEM resolution settings from the plan's [resolution], by flattened key name ("rock.radius_mm";
  /// dem_engine/channel_cell_config.hpp), values as read.
  std::map<std::string, dem::ConfigValue> resolution;
  /// Stable file-name-safe identity, e.g. "m20-40_c8_E32_t0.75_s1"; a conventional reference point (a
  /// uniform layer, conventional()) is prefixed "u": "um20-40_c8_E32_t1_s1".
  std::string key() const;
  /// True for a conventional reference point: resolution cell.layout = "uniform" (DESIGN.md §10).
  bool conventional() const;
};

/// The resolution as the spec hash sees it (store.hpp spec_hash): "name:value," per key in name order,
/// each key under its old plan name where it has one (dem::CellKey::old_name, so points stored before
/// the one naming keep their hash), numbers and flags (1/0) as exact hex floats, texts quoted, lists
/// as hex floats joined by ';'.
std::string resolution_hash_text(const std::map<std::string, dem::ConfigValue>& resolution);

/// What the DEM records at one stress stage (SI).
struct StageRecord {
  double stress_Pa = 0;
  double porosity = 0;
  double channel_aperture_m = 0;
  double pillar_aperture_m = 0;
  double pillar_height_m = 0;
  double pillar_radius_m = 0;
  double tensile_failures = 0;
  double shear_failures = 0;
  /// Cumulative rock-plate bond failures (tension, shear). A point file of format 1 did not record them:
  /// NaN there.
  double rock_tensile_failures = 0;
  double rock_shear_failures = 0;
  double unbalanced_ratio = 0;
  double steps = 0;
  bool converged = false;
};

struct PointResult {
  PointSpec spec;
  double tau_actual = 0;  ///< τ of the cell actually built (adjusted to the rock lattice)
  double initial_bonds = 0;
  std::vector<StageRecord> stages;
  double wall_seconds = 0;
};

/// Progress of one point: fraction done in [0, 1] and a short status text.
using Progress = std::function<void(double fraction, const std::string& status)>;
using PointRunner = std::function<PointResult(const PointSpec&, const Progress&)>;

}  // namespace chanfrac::campaign
