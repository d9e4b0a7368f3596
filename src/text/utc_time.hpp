#pragma once
// The one timestamp format of every record the tools write (store point files and lock files, table
// provenance, the calibration record): ISO 8601 UTC to the second, "2026-12-12T06:30:00Z".
#include <string>

namespace chanfrac::text {

/// The current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string utc_now();

/// Seconds since the Unix epoch of a time written by utc_now(); 0 if `iso` is not in that form.
double utc_seconds(const std::string& iso);

}  // namespace chanfrac::text
