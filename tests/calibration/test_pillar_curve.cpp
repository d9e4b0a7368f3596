// The pillar curve CSV (src/calibration/pillar_curve.hpp): units from the column names, other columns
// ignored, and every bad file named by file, line, column, value and the allowed range.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "calibration/pillar_curve.hpp"

using chanfrac::calibration::parse_pillar_curve;
using chanfrac::calibration::PillarCurve;

TEST_CASE("pillar curve: units in the column names, comments and other columns ignored") {
  const PillarCurve c = parse_pillar_curve(
      "# lab test 3\nstep,strain,stress_MPa,shear_failures\n1,0,0,0\n2,0.001,2.5,0\n\n3,0.002,6,1\n",
      "lab.csv");
  REQUIRE(c.strain.size() == 3);
  CHECK(c.strain[1] == doctest::Approx(0.001));
  CHECK(c.stress[2] == doctest::Approx(6e6));
  const PillarCurve p =
      parse_pillar_curve("Stress_psi, strain_percent\r\n0,0\r\n1000,0.1\r\n2000,0.3\r\n", "f");
  CHECK(p.strain[2] == doctest::Approx(0.003));
  CHECK(p.stress[1] == doctest::Approx(6.894757e6));
  CHECK(parse_pillar_curve("strain,stress_kPa\n0,0\n0.1,5\n0.2,7\n", "f").stress[1] == doctest::Approx(5e3));
}

TEST_CASE("pillar curve: bad files name file, line, column, value and range") {
  const auto throws = [](const std::string& text, const char* needle) {
    CAPTURE(text);
    CHECK_THROWS_WITH_AS(parse_pillar_curve(text, "lab.csv"), doctest::Contains(needle),
                         std::invalid_argument);
  };
  throws("strain,load_kN\n0,0\n", "no stress column; the header needs one of: stress_MPa, stress_kPa");
  throws("eps,stress_MPa\n0,0\n", "no strain column");
  throws("strain,stress_MPa,stress_psi\n", "two stress columns");
  throws("strain,stress_MPa\n0,0\n0.1,abc\n0.2,3\n",
         "lab.csv:3: column 'stress_MPa' (column 2): value 'abc' is not a number");
  throws("strain,stress_MPa\n0,0\n0.1,1\n0.1,3\n",
         "lab.csv:4: column 'strain' (column 1): value '0.1' not above the previous");
  throws("strain,stress_MPa\n0,0\n1.2,1\n1.3,3\n", "value '1.2' outside [0, 0.95]");
  throws("strain,stress_MPa\n0,0\n0.1,1\n0.2,2e5\n", "value '2e5' outside [-10, 10000] MPa");
  throws("strain,stress_MPa\n0,0\n0.1\n", "lab.csv:3: 1 cells, but column 'stress_MPa' is column 2");
  throws("strain,stress_MPa\n0,0\n0.1,1\n", "2 data rows; a curve needs at least 3");
  throws("strain,stress_MPa\n0,0\n0.1,0\n0.2,-1\n", "no positive stress");
  throws("# only a comment\n", "lab.csv");
}
