#pragma once
// The text form of a design run (`chanfrac design`, the default format): a summary table of every
// designed well (τ*, band and K* with their intervals when computed, τ_rec, pumped τ), then one block
// per well (stability along the band, pulse times, warnings, notes), then the rejected rows.
// Printed digits are no finer than the interval of the number (decimals_for_width).
#include <string>

#include "design/design_output.hpp"

namespace chanfrac::design {

/// The text of a run (ends with a newline). `table_line` describes the table (file, generator, ...).
std::string design_text(const DesignRun& run, const std::string& table_line);

/// "v [lo, hi]" with decimals from the interval's width (no interval: v with `fallback` decimals).
std::string with_interval(double v, const Interval* i, int fallback = 3);

}  // namespace chanfrac::design
