#pragma once
// The DEM response table (DESIGN.md §6): axes, fields of shape [mesh, conc, E, τ, σ], provenance.
// In memory everything is SI; HDF5 I/O is in table_io.hpp (the only place that includes HDF5).
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace chanfrac::surrogate {

/// Schema written by this chanfrac (layout: docs/formats.md "Response table (HDF5): schema 3"). Version 2
/// adds a Fletcher-32 checksum to every dataset (checked by HDF5 on every read) and checksummed metadata;
/// version 3 the closed mask, the per-seed values and the conventional reference. Versions 1 (no
/// checksums, read without the integrity check; Provenance::checksummed) and 2 are still read.
inline constexpr int schema_version = 3;
inline constexpr int oldest_schema_version = 1;

/// A proppant size class such as "20/40": diameters in m.
struct Mesh {
  std::string label;
  double d_min_m;
  double d_max_m;
  double d_ave_m;
};

/// The table's five axes, each strictly increasing (mesh by d_ave).
struct Axes {
  std::vector<Mesh> mesh;
  std::vector<double> concentration_kg_m2;  ///< areal proppant mass over the pillar footprint
  std::vector<double> modulus_Pa;           ///< rock Young's modulus E
  std::vector<double> tau;                  ///< time ratio t_p/t_f (actual cell value)
  std::vector<double> stress_Pa;            ///< closure stress σ

  std::array<std::size_t, 5> shape() const {
    return {mesh.size(), concentration_kg_m2.size(), modulus_Pa.size(), tau.size(), stress_Pa.size()};
  }
  std::size_t size() const;
  /// True if the mesh axis holds the label (e.g. "20/40").
  bool has_mesh(const std::string& label) const;
  /// Row-major flat index of node (im, ic, ie, it, is).
  std::size_t index(std::size_t im, std::size_t ic, std::size_t ie, std::size_t it, std::size_t is) const;
};

/// A mesh label as it appears in file names: '/' written as '-' ("20/40" → "20-40").
std::string mesh_file_tag(const std::string& label);

/// The table file beside `table` with "-<tag>" added to its name: ("d/t.h5", "grid") → "d/t-grid.h5",
/// ("d/t.h5", "{mesh}") → "d/t-{mesh}.h5". The one rule for the campaign's companion tables (full grid,
/// per-mesh tables), so `chanfrac design` finds what `campaign assemble` wrote.
std::filesystem::path sibling_table(const std::filesystem::path& table, const std::string& tag);

/// Fields stored per node. Names are the HDF5 dataset names under /fields.
enum class Field : int {
  porosity,          ///< pillar porosity φ [-]
  channel_aperture,  ///< w_f midway between pillars [m]
  pillar_aperture,   ///< aperture at the pillar [m]
  pillar_height,     ///< [m]
  pillar_radius,     ///< mean pillar radius (spreading) [m]
  tensile_failures,  ///< cumulative tensile bond failures [-]
  shear_failures,    ///< cumulative shear bond failures [-]
  initial_bonds,     ///< bonds installed in the pillar before loading [-]
};
inline constexpr std::size_t field_count = 8;
const char* field_name(Field f);                 ///< "porosity", "channel_aperture", ...
const char* field_units(Field f);                ///< "1", "m", ...
Field field_from_name(const std::string& name);  ///< throws std::invalid_argument listing valid names

/// h0 recorded for tables that did not store it (written before the attribute existed and with no
/// resolution.pillar_height_mm in their plan): the DEM channel cell's pillar height then, 6 mm (DESIGN §5).
inline constexpr double unrecorded_pillar_height_m = 6e-3;

/// Provenance written as root attributes.
struct Provenance {
  std::string generator_version;
  std::string git_commit;
  std::string created_utc;  ///< ISO 8601
  std::string plan_text;    ///< the campaign plan, verbatim
  std::string rock_model;   ///< e.g. "BCC bonded, R=0.5 mm, calibrated E_c"
  std::string geometry;     ///< e.g. "periodic square cell, r=5 mm, h0=6 mm"
  /// Schema of the file it was read from (read_table); write_table always writes schema_version.
  int schema_version = surrogate::schema_version;
  /// True when every dataset's checksum was verified on reading (schema 2); false for schema 1 files.
  bool checksummed = true;
  /// How the DEM grains were sized from the paper's Table 2 (model/mesh.hpp): "paper-radius" or
  /// "sieve-diameter". Root attribute grain_size; a table without it reads as "paper-radius", the reading
  /// every table was made with before the attribute existed (read_table, table_io.hpp).
  std::string grain_size = "paper-radius";
  /// Initial pillar height h0 of the DEM runs [m] (root attribute initial_pillar_height_m), the reference
  /// of the design's height retention.
  double initial_pillar_height_m = unrecorded_pillar_height_m;
  /// Where initial_pillar_height_m came from when reading ("table attribute", "plan text ...", or the
  /// unrecorded default); empty for a table built in memory.
  std::string initial_pillar_height_source{};
};

/// A seed's state at a node, as stored in /seeds/state (campaign/node_state.hpp is the rule).
enum class SeedCode : unsigned char { none = 0, open = 1, closed = 2, unsettled = 3 };

/// Per-seed values of a grid (schema 3): seeds[s] is the packing seed of trailing index s; values[f]
/// and state hold nodes × seeds.size() entries, [node · S + s]; a value is NaN where the seed is not
/// open at the node. Empty `seeds`: none stored (schemas 1 and 2, hand-built tables).
struct SeedValues {
  std::vector<std::uint64_t> seeds;
  std::array<std::vector<double>, field_count> values;
  std::vector<unsigned char> state;  ///< SeedCode per node and seed
  std::size_t count() const { return seeds.size(); }
};

/// The conventional reference (schema 3, DESIGN.md §10; docs/formats.md): uniform proppant layers on the
/// main grid's mesh, c, E and σ axes and their own τ axis (axes.tau: the τ whose channel-cell mass
/// c τ/(1 + τ) each layer holds). Fields as in Table (porosity; channel_aperture is the layer's aperture
/// w, stored as /conventional/thickness); only porosity and channel_aperture are stored in the file.
struct ConventionalGrid {
  Axes axes;
  std::vector<double> porosity, thickness;  ///< mean over the node's open seeds [-], [m]
  std::vector<double> porosity_spread, thickness_spread;
  std::vector<unsigned char> valid, closed;
  std::vector<int> seeds;  ///< seeds averaged per node
  /// Per seed, [node · S + s] with S the table's SeedValues::count() (empty when that is 0).
  std::vector<double> seed_porosity, seed_thickness;
  std::vector<unsigned char> seed_state;
};

struct Table {
  Axes axes;
  /// values[f] has axes.size() entries, row-major [mesh, conc, E, τ, σ]; mean over seeds.
  std::array<std::vector<double>, field_count> values;
  /// spread[f]: standard deviation over packing seeds (0 where one seed ran).
  std::array<std::vector<double>, field_count> spread;
  /// 1 where the node holds a usable DEM result (campaign/node_state.hpp: an open node, every value
  /// finite).
  std::vector<unsigned char> valid;
  std::vector<int> seeds;  ///< number of seeds averaged per node
  /// 1 where the fracture closed (schema 3; campaign/node_state.hpp): valid 0, values NaN, K = 0. Empty
  /// or all 0 for tables without closed nodes (schemas 1 and 2).
  std::vector<unsigned char> closed;
  SeedValues per_seed;                           ///< schema 3; empty for older tables
  std::optional<ConventionalGrid> conventional;  ///< schema 3 with a [conventional] plan section
  Provenance provenance;

  bool is_closed(std::size_t flat) const { return !closed.empty() && closed[flat] != 0; }
  bool has_closed() const;

  /// Allocate every field for the given axes (NaN values, zero spread, invalid mask, nothing closed, no
  /// per-seed values, no conventional reference).
  static Table allocate(Axes axes);
  double& at(Field f, std::size_t flat) { return values[static_cast<int>(f)][flat]; }
  double at(Field f, std::size_t flat) const { return values[static_cast<int>(f)][flat]; }
};

/// Allowed range of a field's values at a valid node, as text ("(0, 1)", "[0, inf)"), and whether `v` is
/// inside it. The assembly's validity rules (campaign/assemble.hpp): 0 < porosity < 1, channel aperture
/// > 0; lengths, bond counts and failure counts >= 0. Spreads (standard deviations) are >= 0.
const char* field_allowed(Field f);
bool field_value_allowed(Field f, double v);

/// Node `flat` in table coordinates: "[im, ic, ie, it, is] (mesh 30/50, c 8 kg/m^2, E 32 GPa, tau 0.75,
/// sigma 50 MPa)".
std::string node_text(const Axes& a, std::size_t flat);

/// Check axes are non-empty and strictly increasing, sizes match, values and spreads finite where valid.
/// Throws std::invalid_argument naming the axis or field, the node (node_text) and the value. The
/// structural check every table passes (the interpolator's too, whatever its numbers mean).
void validate(const Table& t);

/// validate(), and at every valid node the physical rules of a response table: each value inside its
/// field's allowed range (field_allowed), spreads >= 0, at least one seed. What write_table and read_table
/// enforce. Throws std::invalid_argument naming the field, the node, the value and the allowed range.
void validate_response(const Table& t);

}  // namespace chanfrac::surrogate
