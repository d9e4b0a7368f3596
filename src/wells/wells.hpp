#pragma once
// Well files: CSV with the unit in every column name (format documented in data/wells/README.md).
//
// One header line naming the columns (any order), then one well per line. Lines starting with '#' and
// blank lines are ignored; cells may be double-quoted; an empty cell means "not given". Required columns:
// id, type, min_horizontal_stress_MPa, modulus_GPa, mesh. Every other column of `well_columns()` is
// optional. Values are converted to SI on reading (MPa → Pa, GPa → Pa, min → s, mm → m, mD → m²,
// m³/min → m³/s).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chanfrac::wells {

/// One well, SI inside. Optional fields are absent in the file (empty cell or missing column).
struct Well {
  std::string id;
  std::string fracturing_type;                ///< "channel" or "conventional"
  double min_horizontal_stress_Pa;            ///< closure stress σ
  double modulus_Pa;                          ///< rock Young's modulus E
  std::string mesh;                           ///< proppant mesh label of model/mesh.hpp, e.g. "30/50"
  std::optional<double> concentration_kg_m2;  ///< absent ⇒ design uses 8 kg/m² and says so
  std::optional<double> poisson_ratio;
  std::optional<double> depth_top_m, depth_bottom_m, pay_zone_m;
  std::optional<double> pressure_coefficient_lo_g_cm3, pressure_coefficient_hi_g_cm3;
  std::optional<double> permeability_m2;
  std::optional<double> porosity_lo, porosity_hi;
  std::optional<double> t_p_s, t_f_s;  ///< pumped pulse times
  std::optional<double> proppant_volume_m3;
  std::optional<double> lambda_reported;         ///< λ as the source states it (for cross-check)
  std::optional<double> tau_reported;            ///< τ as the source states it
  std::optional<double> pump_rate_m3_per_s;      ///< Q
  std::optional<double> perforations;            ///< N
  std::optional<double> perforation_efficiency;  ///< η
  std::optional<double> initial_aperture_m;      ///< w0
  std::optional<double> pillar_radius_m;         ///< r, or
  std::optional<double> pulse_period_s;          ///< t_tot
  int line = 0;                                  ///< 1-based line in the file
  /// Reported range of the pump rate (informational; the pulse schedule needs the single value Q above).
  std::optional<double> pump_rate_lo_m3_per_s, pump_rate_hi_m3_per_s;

  /// Pumped τ = t_p / t_f if both are given.
  std::optional<double> tau_pumped() const;
  /// True for fracturing_type == "conventional".
  bool conventional() const { return fracturing_type == "conventional"; }
};

/// One rejected line: file, line, column, value and what was allowed.
struct WellError {
  int line;
  std::string column;
  std::string value;
  std::string message;  ///< full text, e.g. "wells.csv:4: column 'sigma_MPa' value '-3': must be > 0"
  std::string id;       ///< well id of the line if it could be read, else empty
};

struct WellFile {
  std::vector<Well> wells;        ///< the good rows
  std::vector<WellError> errors;  ///< the bad rows (a bad row never stops the good ones)
};

/// One column of the format: name (unit in the name), whether it is required, and its meaning.
struct ColumnSpec {
  std::string_view name;
  bool required;
  std::string_view meaning;  ///< includes the allowed range
};
/// Every column the reader accepts, in the documented order.
const std::vector<ColumnSpec>& well_columns();

/// Largest well file read_wells accepts (a field's wells take kilobytes).
inline constexpr std::size_t max_well_file_bytes = std::size_t{16} << 20;

/// Parse a well CSV. Header problems (missing required or unknown columns) throw std::runtime_error
/// naming the file and column; row problems are collected in WellFile::errors (all problems of a row,
/// one WellError each; the row is then left out of WellFile::wells; a second row with an earlier row's id
/// is an error too). Whole-file problems throw std::runtime_error naming the file: a directory, more than
/// max_well_file_bytes, an empty file, only comments, a header and no rows, CR-only line endings, a
/// byte-order mark after the start.
WellFile read_wells(const std::filesystem::path& file);

/// As read_wells, from text already in memory; `name` is used in messages in place of the file name.
WellFile parse_wells(std::string_view text, const std::string& name);

}  // namespace chanfrac::wells
