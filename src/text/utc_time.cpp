// The ISO 8601 UTC timestamp (utc_time.hpp).
#include "text/utc_time.hpp"

#include <array>
#include <ctime>
#include <iomanip>
#include <sstream>

namespace chanfrac::text {

namespace {
constexpr const char* kFormat = "%Y-%m-%dT%H:%M:%SZ";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::array<char, 32> buf{};
  std::strftime(buf.data(), buf.size(), kFormat, &tm);
  return buf.data();
}

double utc_seconds(const std::string& iso) {
  std::tm tm{};
  std::istringstream in(iso);
  in >> std::get_time(&tm, kFormat);
  if (in.fail()) return 0.0;
  return static_cast<double>(timegm(&tm));
}

}  // namespace chanfrac::text
