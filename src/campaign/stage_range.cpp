// The stage list {start, step, max} (stage_range.hpp).
#include "campaign/stage_range.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace chanfrac::campaign {

std::vector<double> expand_stage_range(double start, double step, double max, const std::string& field,
                                       std::size_t max_count) {
  if (!std::isfinite(start))
    throw std::invalid_argument(fmt::format("{}.start = {} must be finite", field, start));
  if (!std::isfinite(max)) throw std::invalid_argument(fmt::format("{}.max = {} must be finite", field, max));
  if (!(step > 0.0) || !std::isfinite(step))
    throw std::invalid_argument(fmt::format("{}.step = {} must be > 0 (and finite)", field, step));
  if (max < start)
    throw std::invalid_argument(fmt::format("{}.max = {} is below start = {}", field, max, start));
  const double count = std::floor((max - start) / step + 1e-9) + 1.0;
  if (!(count <= static_cast<double>(max_count))) {
    throw std::invalid_argument(fmt::format(
        "{} = {{start = {}, step = {}, max = {}}} gives {:.0f} stages (at most {} allowed; is the "
        "step in the right unit?)",
        field, start, step, max, count, max_count));
  }
  const auto n = static_cast<std::size_t>(count);
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = start + static_cast<double>(i) * step;
    out.push_back(i + 1 == n && v > max ? max : v);
  }
  return out;
}

}  // namespace chanfrac::campaign
