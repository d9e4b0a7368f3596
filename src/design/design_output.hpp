#pragma once
// The machine-readable forms of a design run (`chanfrac design --format json|csv`): one document for
// all wells of a well file, the designed ones and the rejected rows. JSON follows json/document.hpp
// (schema_version design_json_schema_version, chanfrac version, shortest round-trip numbers, valid
// UTF-8); CSV has one row per designed well, header first. Field names carry their units.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "design/design.hpp"
#include "design/out_units.hpp"
#include "wells/wells.hpp"

namespace chanfrac::design {

/// Version of the design JSON document; raise it when a field changes meaning or goes away.
///   1  2026-12-17: first versioned form (fields as before, plus the document header)
///   2  2026-12-17: issue 18 - tau_recommended by the stability rule (recommendation_reason), intervals
///      (tau_star_interval, band_lo_interval, band_hi_interval, K_star_interval_*), stress basis and pore
///      pressure, production (F_CD, folds, production_ratio_channel_over_conventional), pump_cycles,
///      "units": with --units field the dimensional names carry field units (sigma_psi, E_Mpsi, ...);
///      added later in version 2 (no field changed meaning): pump_stages, conventional_reference(_text),
///      and conventional_areal_mass follows --units like the other dimensional names
inline constexpr int design_json_schema_version = 2;

/// A well that got a design.
struct DesignedWell {
  const wells::Well* well;
  Result result;
};

/// A well that got no design: a bad row of the well file, or a design error.
struct RejectedWell {
  int line;
  std::string id;
  std::string message;
  std::string column;
  std::string value;
};

/// Everything one design run reports.
struct DesignRun {
  std::string table_file;
  double band_fraction = 0.9;
  std::vector<DesignedWell> designed;
  std::vector<RejectedWell> rejected;
  std::string recommendation_rule;  ///< recommendation_rule(thresholds) of the run
  OutUnits units{};
  /// The table holds the conventional reference (/conventional, schema 3): each well's conventional pack
  /// is read from it (conventional_source "table") unless its query falls outside; else the analytical
  /// fallback for every well.
  bool table_has_conventional = false;
};

/// The run-level sentence on the conventional reference (text header, JSON `conventional_reference`).
std::string conventional_reference_text(const DesignRun& run);

/// The stage rows of every designed well's pump cycles as CSV (`--format stages`): id, cycle, tau, pulse,
/// minutes, volume_m3, volume_bbl, proppant_kg, proppant_lb (both units always), header first.
std::string design_stages_csv(const DesignRun& run);

/// The JSON document of a run (ends with a newline).
std::string design_json(const DesignRun& run);

/// The CSV table of the designed wells (header line first; rejected rows are not in it).
std::string design_csv(const DesignRun& run);

// The pieces of the three forms above, for writing a run well by well as each is designed (`chanfrac
// design` streams them; json::StreamWriter lays them out as design_json does): the document's members
// before "wells" (run.designed and run.rejected unused), one element of "wells", one of "rejected"; the
// CSV header line and one well's row(s), each line ending with a newline.
nlohmann::ordered_json design_json_header(const DesignRun& run);
nlohmann::ordered_json design_json_well(const DesignedWell& d, const OutUnits& u);
nlohmann::ordered_json design_json_rejected(const RejectedWell& x);
std::string design_csv_header(const OutUnits& u);
std::string design_csv_row(const DesignedWell& d, const OutUnits& u);
std::string design_stages_csv_header();
std::string design_stages_csv_rows(const DesignedWell& d);

}  // namespace chanfrac::design
