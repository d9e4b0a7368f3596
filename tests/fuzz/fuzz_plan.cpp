// libFuzzer target: the campaign plan parser (campaign::parse_plan) and the point expansion `campaign run`
// makes next. Refusals are std::invalid_argument; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "campaign/plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const chanfrac::campaign::Plan plan = chanfrac::campaign::parse_plan(text, "fuzz.toml");
    if (plan.point_count() <= 2000) (void)chanfrac::campaign::expand(plan);  // keeps an execution short
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
