// Display units of a design's output (out_units.hpp).
#include "design/out_units.hpp"

#include "model/units.hpp"
#include "text/number.hpp"

namespace chanfrac::design {

namespace {

constexpr double gallon = units::barrel / 42.0;  // m³ (US gallon)

std::string with_unit(double v, int digits, const char* unit) {
  return text::significant(v, digits) + " " + unit;
}

}  // namespace

double OutUnits::stress(double Pa) const { return field ? units::psi_from_Pa(Pa) : units::MPa_from_Pa(Pa); }
double OutUnits::modulus(double Pa) const { return field ? Pa / units::Mpsi : units::GPa_from_Pa(Pa); }
double OutUnits::conc(double kg_m2) const { return field ? kg_m2 / units::lb_per_ft2 : kg_m2; }
double OutUnits::length(double m) const { return field ? m / units::foot : m; }
double OutUnits::small(double m) const { return field ? m / units::inch : units::mm_from_m(m); }

std::string OutUnits::stress_text(double Pa, int digits) const {
  return with_unit(stress(Pa), digits, field ? "psi" : "MPa");
}
std::string OutUnits::modulus_text(double Pa, int digits) const {
  return with_unit(modulus(Pa), digits, field ? "Mpsi" : "GPa");
}
std::string OutUnits::conc_text(double kg_m2, int digits) const {
  return with_unit(conc(kg_m2), digits, field ? "lb/ft^2" : "kg/m^2");
}
std::string OutUnits::length_text(double m, int digits) const {
  return with_unit(length(m), digits, field ? "ft" : "m");
}
std::string OutUnits::small_text(double m, int digits) const {
  return with_unit(small(m), digits, field ? "in" : "mm");
}
std::string OutUnits::volume_text(double m3, int digits) const {
  return field ? with_unit(m3 / units::barrel, digits, "bbl") : with_unit(m3, digits, "m3");
}
std::string OutUnits::rate_text(double m3_s, int digits) const {
  return field ? with_unit(m3_s / units::bbl_per_min, digits, "bbl/min")
               : with_unit(m3_s * units::minute, digits, "m3/min");
}
std::string OutUnits::density_text(double kg_m3, int digits) const {
  return field ? with_unit(kg_m3 * gallon / units::pound, digits, "lb/gal")
               : with_unit(kg_m3, digits, "kg/m3");
}

}  // namespace chanfrac::design
