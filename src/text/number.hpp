#pragma once
// Numbers in messages, notes and warnings: one formatter for the prose the libraries write (design notes,
// well-file errors, recommendations), so the same value reads the same everywhere. Machine-readable
// output (JSON, CSV, tables) does not use it: it writes shortest round-trip numbers (json/document.hpp).
#include <string>

namespace chanfrac::text {

/// `v` with at most `digits` significant digits, as printf's "%.{digits}g" in the C locale: trailing
/// zeros dropped, exponent form when the exponent is < -5 or >= digits ("1.23", "0.5", "1.23e+06",
/// "inf", "nan"). `digits` below 1 counts as 1.
std::string significant(double v, int digits);

}  // namespace chanfrac::text
