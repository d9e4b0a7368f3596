#pragma once
// A pillar-compression stress–strain curve from a CSV file (a user's lab test, or `chanfrac dem pillar`'s
// curve.csv): the format's one home.
//
// Format: UTF-8 text, '#' starts a comment line, blank lines are skipped; the first other line is the
// header. The units are in the column names: one strain column, `strain` (dimensionless, compression
// positive) or `strain_percent`, and one stress column, `stress_MPa`, `stress_kPa`, `stress_Pa` or
// `stress_psi` (axial, compression positive). Other columns are ignored (curve.csv's step, failures, …).
// Rows: strain in [0, 0.95] and strictly increasing, stress finite in [-10, 10,000] MPa; at least 3 rows
// and a largest stress > 0.
#include <string>
#include <string_view>
#include <vector>

namespace chanfrac::calibration {

struct PillarCurve {
  std::vector<double> strain;  ///< [-], strictly increasing
  std::vector<double> stress;  ///< [Pa]
};

/// Parses curve text; `name` is used in messages. Throws std::invalid_argument naming the file, the line,
/// the column, the value and the allowed range (or the accepted column names).
PillarCurve parse_pillar_curve(std::string_view text, const std::string& name);

/// Reads and parses a curve file (throws std::invalid_argument if it cannot be read or exceeds 64 MiB).
PillarCurve load_pillar_curve(const std::string& path);

}  // namespace chanfrac::calibration
