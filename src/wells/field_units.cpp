// Field-unit columns of the well file (field_units.hpp).
#include "wells/field_units.hpp"

#include <fmt/format.h>

#include <limits>

#include "model/units.hpp"

namespace chanfrac::wells {

namespace {

constexpr double psi_in_MPa = units::psi / units::MPa;
constexpr double Mpsi_in_GPa = units::Mpsi / units::GPa;
constexpr double bbl_in_m3 = units::barrel;
constexpr double ft_in_m = units::foot;
constexpr double in_in_mm = units::inch / units::mm;

}  // namespace

const std::vector<UnitQuantity>& unit_quantities() {
  // Plausible limits: the range of oil and gas wells that channel fracturing (or any propped fracture)
  // is designed for, wide enough to pass every real well and narrow enough to catch a unit slip of
  // the other column (psi vs MPa: ×145; Mpsi vs GPa: ×6.9; ft vs m: ×3.3 is caught only at the ends).
  static const std::vector<UnitQuantity> q = {
      {"min_horizontal_stress_MPa", "MPa", "min_horizontal_stress_psi", "psi", psi_in_MPa, 1.0, 250.0},
      {"modulus_GPa", "GPa", "modulus_Mpsi", "Mpsi", Mpsi_in_GPa, 0.5, 150.0},
      {"concentration_kg_m2", "kg/m^2", "concentration_lb_ft2", "lb/ft^2", units::lb_per_ft2, 0.2, 60.0},
      {"pump_rate_m3_min", "m^3/min", "pump_rate_bpm", "bbl/min", bbl_in_m3, 0.1, 40.0},
      {"pump_rate_lo_m3_min", "m^3/min", "pump_rate_lo_bpm", "bbl/min", bbl_in_m3, 0.1, 40.0},
      {"pump_rate_hi_m3_min", "m^3/min", "pump_rate_hi_bpm", "bbl/min", bbl_in_m3, 0.1, 40.0},
      {"depth_top_m", "m", "depth_top_ft", "ft", ft_in_m, 10.0, 12000.0},
      {"depth_bottom_m", "m", "depth_bottom_ft", "ft", ft_in_m, 10.0, 12000.0},
      {"pay_zone_m", "m", "pay_zone_ft", "ft", ft_in_m, 0.1, 2000.0},
      {"initial_aperture_mm", "mm", "initial_aperture_in", "in", in_in_mm, 0.1, 60.0},
      {"half_length_m", "m", "half_length_ft", "ft", ft_in_m, 1.0, 5000.0},
      {"bottomhole_flowing_pressure_MPa", "MPa", "bottomhole_flowing_pressure_psi", "psi", psi_in_MPa, 0.0,
       250.0},
  };
  return q;
}

const UnitQuantity* unit_quantity_of(std::string_view column, bool& is_field) {
  for (const UnitQuantity& q : unit_quantities()) {
    if (q.si_column == column || q.field_column == column) {
      is_field = q.field_column == column;
      return &q;
    }
  }
  return nullptr;
}

double to_si_column_unit(const UnitQuantity& q, bool is_field, double v) {
  return is_field ? v * q.field_to_si : v;
}

std::string conversion_echo(const UnitQuantity& q, double field_value) {
  return fmt::format("{:g} {} = {:.4g} {}", field_value, q.field_unit, field_value * q.field_to_si,
                     q.si_unit);
}

std::string plausibility_problem(const UnitQuantity& q, bool is_field, double v) {
  const double si = to_si_column_unit(q, is_field, v);
  if (si >= q.plausible_lo && si <= q.plausible_hi) return "";
  std::string m = fmt::format("{:g} {} is implausible for {} (plausible {:g}-{:g} {})", v,
                              is_field ? q.field_unit : q.si_unit, is_field ? q.field_column : q.si_column,
                              q.plausible_lo, q.plausible_hi, q.si_unit);
  // Read in the other column's unit, is it plausible?
  const double other = is_field ? v : v * q.field_to_si;
  if (other >= q.plausible_lo && other <= q.plausible_hi) {
    m += is_field ? fmt::format("; as {} it is plausible: did you mean {}?", q.si_unit, q.si_column)
                  : fmt::format("; as {} it would be {} : did you mean {}?", q.field_unit,
                                conversion_echo(q, v), q.field_column);
  }
  return m;
}

}  // namespace chanfrac::wells

namespace chanfrac::wells {

std::string well_template(bool field_units) {
  struct Cell {
    std::string_view si_column;
    double si_value;     ///< in the SI column's unit; NaN: left empty
    double field_value;  ///< the same, rounded as a field file would carry it
  };
  const double none = std::numeric_limits<double>::quiet_NaN();
  // A11-X2 (paper Table 3; pump rate the middle of its 5-6 m3/min); p_wf and x_f left for the user.
  const std::vector<Cell> numbers = {
      {"min_horizontal_stress_MPa", 52.0, 7540.0},
      {"modulus_GPa", 34.0, 4.93},
      {"concentration_kg_m2", 8.0, 1.6},
      {"depth_top_m", 3612.4, 11852.0},
      {"depth_bottom_m", 3812.8, 12509.0},
      {"pay_zone_m", 23.9, 78.4},
      {"pump_rate_m3_min", 5.5, 34.6},
      {"half_length_m", none, none},
      {"bottomhole_flowing_pressure_MPa", none, none},
  };
  std::string out =
      "# chanfrac well file (format: data/wells/README.md). One well per line; an empty cell means not "
      "given.\n"
      "# Units are in the column names; each quantity in one unit per file (SI or field, e.g. _MPa or "
      "_psi).\n"
      "# Required: id, type (channel|conventional), min_horizontal_stress, modulus, mesh (40/70, 30/50, "
      "20/40).\n"
      "# The example row is well A11-X2 of the paper's Table 3. Design it: chanfrac design THIS_FILE\n";
  std::string header =
      "id,type,mesh,permeability_mD,pressure_coefficient_lo_g_cm3,t_p_min,t_f_min,proppant_volume_m3";
  std::string row = "A11-X2,channel,30/50,5.3,1.48,2.04,1.82,52.7";
  for (const Cell& c : numbers) {
    bool is_field = false;
    const UnitQuantity* q = unit_quantity_of(c.si_column, is_field);
    header += ',';
    header += field_units ? q->field_column : q->si_column;
    row += ',';
    if (c.si_value == c.si_value) row += fmt::format("{:g}", field_units ? c.field_value : c.si_value);
  }
  return out + header + "\n" + row + "\n";
}

}  // namespace chanfrac::wells
