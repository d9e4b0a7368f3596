#pragma once
// Field units of the well file (issue 18; DESIGN.md §3): a quantity may come in its SI column or in a
// field-unit column, never both in one file. The reader converts a field column's value into the SI
// column's unit at the edge (the one conversion per quantity below), echoes it ("7250 psi = 49.99 MPa"),
// and checks every value of the quantity against plausible limits; a value outside them is refused with
// the unit it would be plausible in ("did you mean min_horizontal_stress_psi?").
//
//   quantity                    SI column                         field column                      1 field
//   unit minimum horizontal stress   min_horizontal_stress_MPa min_horizontal_stress_psi         6.894757e-3
//   MPa rock modulus                modulus_GPa modulus_Mpsi                      6.894757 GPa proppant
//   concentration      concentration_kg_m2               concentration_lb_ft2              4.882428 kg/m²
//   pump rate (and lo/hi)       pump_rate[_lo|_hi]_m3_min         pump_rate[_lo|_hi]_bpm            0.1589873
//   m³/min depth (top, bottom)         depth_top_m, depth_bottom_m       depth_top_ft, depth_bottom_ft 0.3048
//   m pay zone                    pay_zone_m                        pay_zone_ft                       0.3048
//   m initial aperture            initial_aperture_mm               initial_aperture_in               25.4 mm
//   fracture half-length        half_length_m                     half_length_ft                    0.3048 m
//   bottom-hole flowing press.  bottomhole_flowing_pressure_MPa bottomhole_flowing_pressure_psi   6.894757e-3
//   MPa
// Plausible limits (in the SI column's unit) are in field_units.cpp beside each row.
#include <string>
#include <string_view>
#include <vector>

namespace chanfrac::wells {

struct UnitQuantity {
  std::string_view si_column;     ///< e.g. "min_horizontal_stress_MPa"
  std::string_view si_unit;       ///< "MPa"
  std::string_view field_column;  ///< "min_horizontal_stress_psi"
  std::string_view field_unit;    ///< "psi"
  double field_to_si;             ///< one field unit in the SI column's unit
  double plausible_lo;            ///< SI column's unit
  double plausible_hi;
};

/// Every quantity that has a field-unit column, in the order above.
const std::vector<UnitQuantity>& unit_quantities();

/// The quantity a column belongs to (SI or field column), or nullptr; `is_field` says which.
const UnitQuantity* unit_quantity_of(std::string_view column, bool& is_field);

/// The value in the SI column's unit: v × field_to_si for a field column, v itself otherwise.
double to_si_column_unit(const UnitQuantity& q, bool is_field, double v);

/// "7250 psi = 49.99 MPa" (4 significant digits on the right).
std::string conversion_echo(const UnitQuantity& q, double field_value);

/// Empty if the value (as written in its column) is plausible; else why not, with the other column it
/// would be plausible in if there is one.
std::string plausibility_problem(const UnitQuantity& q, bool is_field, double v);

}  // namespace chanfrac::wells

namespace chanfrac::wells {

/// A starter well file (`chanfrac wells template`): comment lines on the format, the header with the
/// required and the common optional columns in SI or field units, and one example well (A11-X2 of the
/// paper's Table 3, its numbers converted for field units). It reads back through read_wells.
std::string well_template(bool field_units);

}  // namespace chanfrac::wells
