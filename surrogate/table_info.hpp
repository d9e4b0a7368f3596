#pragma once
// What a response table holds, summarised for `chanfrac table info` (DESIGN.md §6): per-field ranges
// over the valid nodes (lengths shown in mm), valid fraction, seeds, the numeric axes in display
// units, and the JSON document of all that (json/document.hpp; schema_version table_info_schema_version;
// the table's own HDF5 schema version is table_schema_version).
#include <cstddef>
#include <string>
#include <vector>

#include "surrogate/table.hpp"

namespace chanfrac::surrogate {

/// Version of the table-info JSON document; raise it when a field changes meaning or goes away.
///   1  2026-12-17: first versioned form (the table's HDF5 schema moved from schema_version to
///      table_schema_version, which was ambiguous with the document's own version)
inline constexpr int table_info_schema_version = 1;

/// How a field is shown: SI lengths in mm, the rest as stored.
struct FieldDisplay {
  std::string units;
  double per_si;
};
FieldDisplay field_display(Field f);

struct FieldStats {
  Field field;
  double min, max, spread_max;  ///< over valid nodes, display units (NaN when no node is valid)
};

struct Summary {
  std::size_t nodes = 0, valid = 0;
  int seeds_min = 0, seeds_max = 0;
  long long seeds_total = 0;  ///< DEM runs behind the valid nodes
  std::vector<FieldStats> fields;
  std::size_t closed = 0;        ///< closed nodes (schema 3; 0 for older tables)
  std::size_t seeds_stored = 0;  ///< length of the per-seed axis (schema 3; 0 when none stored)
  /// The conventional reference grid (schema 3): nodes, valid, closed; all 0 without one.
  std::size_t conventional_nodes = 0, conventional_valid = 0, conventional_closed = 0;
};

Summary summarise(const Table& t);

/// One numeric axis in display units.
struct AxisView {
  const char* key;  ///< JSON key, unit in the name
  const char* label;
  const char* unit;
  std::vector<double> values;
};

/// Concentration [kg/m²], modulus [GPa], τ, stress [MPa].
std::vector<AxisView> numeric_axes(const Axes& a);

/// The JSON document of `table info` for the table read from `file` (ends with a newline).
std::string table_info_json(const std::string& file, const Table& t, const Summary& s);

}  // namespace chanfrac::surrogate
