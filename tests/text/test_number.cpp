// The prose number formatter (text/number.hpp): printf "%g" rules at a given count of significant digits.
#include <doctest/doctest.h>

#include <limits>

#include "text/number.hpp"

using chanfrac::text::significant;

TEST_CASE("significant rounds to the stated digits and drops trailing zeros") {
  CHECK(significant(1.23456, 3) == "1.23");
  CHECK(significant(1.23456, 4) == "1.235");
  CHECK(significant(0.5, 4) == "0.5");
  CHECK(significant(50.0, 3) == "50");
  CHECK(significant(-2.0 / 3.0, 2) == "-0.67");
  CHECK(significant(0.0, 4) == "0");
}

TEST_CASE("significant switches to exponent form outside [1e-5, 10^digits)") {
  CHECK(significant(1234567.0, 3) == "1.23e+06");
  CHECK(significant(999.0, 3) == "999");
  CHECK(significant(1000.0, 3) == "1e+03");
  CHECK(significant(0.0001, 3) == "0.0001");
  CHECK(significant(0.00001234, 3) == "1.23e-05");
}

TEST_CASE("significant writes non-finite values and clamps the digit count") {
  CHECK(significant(std::numeric_limits<double>::infinity(), 3) == "inf");
  CHECK(significant(-std::numeric_limits<double>::infinity(), 3) == "-inf");
  CHECK(significant(std::numeric_limits<double>::quiet_NaN(), 3) == "nan");
  CHECK(significant(1.6, 0) == "2");
  CHECK(significant(1.6, -3) == "2");
}
