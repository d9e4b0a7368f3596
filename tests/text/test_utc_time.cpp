// The one timestamp format (text/utc_time.hpp): closed-form epoch seconds and the round trip of now.
#include <doctest/doctest.h>

#include <ctime>
#include <string>

#include "text/utc_time.hpp"

using chanfrac::text::utc_now;
using chanfrac::text::utc_seconds;

TEST_CASE("utc_seconds reads the ISO 8601 UTC form as seconds since the epoch") {
  CHECK(utc_seconds("1970-01-01T00:00:00Z") == 0.0);
  CHECK(utc_seconds("1970-01-02T00:00:01Z") == 86401.0);
  // 2000-03-01: 30 years (7 leap days) + Jan + Feb of a leap year = 11017 days.
  CHECK(utc_seconds("2000-03-01T12:00:00Z") == 11017.0 * 86400 + 43200);
  CHECK(utc_seconds("not a time") == 0.0);
  CHECK(utc_seconds("") == 0.0);
}

TEST_CASE("utc_now writes YYYY-MM-DDTHH:MM:SSZ that reads back as now") {
  const auto before = static_cast<double>(std::time(nullptr));
  const std::string now = utc_now();
  const auto after = static_cast<double>(std::time(nullptr));
  REQUIRE(now.size() == 20);
  CHECK(now[4] == '-');
  CHECK(now[10] == 'T');
  CHECK(now.back() == 'Z');
  CHECK(utc_seconds(now) >= before);
  CHECK(utc_seconds(now) <= after);
}
