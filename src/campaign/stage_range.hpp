#pragma once
// The closure-stress stage list {start, step, max}, one home for the plan's axes.stress_MPa and the
// channel-cell config's loading.stress_MPa (campaign/plan.cpp and campaign/cell_config.cpp call it).
//
//   n     = floor((max − start) / step + 1e-9) + 1      (the 1e-9 keeps max when step divides the range
//                                                        but rounding puts (max − start)/step just below n−1)
//   σ_i   = start + i · step,  i = 0 … n−1;  a last σ above max by rounding is max itself
//
// A step that does not divide the range stops at the last value ≤ max (start 1, step 2, max 6 gives
// 1, 3, 5). Units are the caller's (MPa in both configs).
#include <cstddef>
#include <string>
#include <vector>

namespace chanfrac::campaign {

/// The most stages one run may have (a step in the wrong unit would otherwise make millions).
inline constexpr std::size_t max_stage_count = 10000;

/// The list above. Throws std::invalid_argument "<field>.step = V must be > 0", "<field>.start = V must
/// be finite", "<field>.max = V is below start = S" or "<field> = {start = …, step = …, max = …} gives N
/// stages (at most max_count allowed)"; callers add the file and line.
std::vector<double> expand_stage_range(double start, double step, double max, const std::string& field,
                                       std::size_t max_count = max_stage_count);

}  // namespace chanfrac::campaign
