// Unit conversions at the edges (DESIGN.md §3), checked against their definitions.
#include <doctest/doctest.h>

#include <cmath>

#include "model/units.hpp"

namespace u = chanfrac::units;

TEST_CASE("1 um^2 cm = 33.24 mD ft") {
  const double mD_ft = u::mD_ft_from_m3(u::m3_from_um2_cm(1.0));
  CHECK(std::abs(mD_ft - 33.24) < 0.005);  // 4 significant digits
  CHECK(u::um2_cm == 1e-14);
}

TEST_CASE("darcy from its definition") {
  // 1 D: 1 cP fluid, 1 cm³/s through 1 cm² over 1 cm under 1 atm: k = μ Q L / (A Δp).
  const double k = 1e-3 * 1e-6 * 1e-2 / (1e-4 * 101325.0);
  CHECK(u::darcy == doctest::Approx(k).epsilon(1e-7));  // the constant is rounded to 7 digits
  CHECK(u::darcy_from_m2(u::m2_from_darcy(0.37)) == doctest::Approx(0.37).epsilon(1e-15));
  CHECK(u::um2_from_m2(u::darcy) == doctest::Approx(0.9869233).epsilon(1e-15));
  CHECK(u::m2_from_um2(u::um2_from_m2(3.3e-10)) == doctest::Approx(3.3e-10).epsilon(1e-15));
}

TEST_CASE("psi from pound-force and inch") {
  const double lbf = 0.45359237 * 9.80665;  // N
  const double in2 = 0.0254 * 0.0254;       // m²
  CHECK(u::psi == doctest::Approx(lbf / in2).epsilon(1e-14));
  CHECK(u::MPa_from_Pa(u::Pa_from_psi(1000.0)) == doctest::Approx(6.894757).epsilon(1e-7));
  CHECK(u::psi_from_Pa(u::Pa_from_psi(8123.0)) == doctest::Approx(8123.0).epsilon(1e-15));
}

TEST_CASE("round trips and SI prefixes") {
  CHECK(u::MPa_from_Pa(u::Pa_from_MPa(49.3)) == doctest::Approx(49.3).epsilon(1e-15));
  CHECK(u::GPa_from_Pa(u::Pa_from_GPa(34.0)) == doctest::Approx(34.0).epsilon(1e-15));
  CHECK(u::mm_from_m(u::m_from_mm(6.0)) == doctest::Approx(6.0).epsilon(1e-15));
  CHECK(u::Pa_from_MPa(1.0) == 1e6);
  CHECK(u::m_from_mm(1.0) == 1e-3);
  CHECK(u::um2_cm_from_m3(u::m3_from_um2_cm(123.4)) == doctest::Approx(123.4).epsilon(1e-15));
  CHECK(u::mD_ft_from_m3(u::m3_from_mD_ft(4100.0)) == doctest::Approx(4100.0).epsilon(1e-15));
  CHECK(u::mD_ft == doctest::Approx(1e-3 * u::darcy * 0.3048).epsilon(1e-15));
  // 1 µm² · 1 cm = 1e-12 m² · 1e-2 m; a 1 D, 1 ft fracture is 1000 mD·ft.
  CHECK(u::mD_ft_from_m3(u::darcy * u::foot) == doctest::Approx(1000.0).epsilon(1e-14));
}
