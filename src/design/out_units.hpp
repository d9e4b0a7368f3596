#pragma once
// Display units of a design's output (`--units si|field`): SI with the paper's units (MPa, GPa, kg/m², m,
// mm, m³, kg) or field units (psi, Mpsi, lb/ft², ft, in, bbl, lb). The design computes in SI; only what
// it prints goes through these: the names of the machine-readable fields (sigma_MPa or sigma_psi) and the
// numbers inside its prose (warnings, notes, assumptions), so that `--units field` leaves no MPa behind.
// Conductivity is always given in both µm²·cm and mD·ft; pump-cycle volumes and masses in both.
#include <string>

namespace chanfrac::design {

struct OutUnits {
  bool field = false;
  std::string stress_key(const std::string& base) const { return base + (field ? "_psi" : "_MPa"); }
  double stress(double Pa) const;
  std::string modulus_key(const std::string& base) const { return base + (field ? "_Mpsi" : "_GPa"); }
  double modulus(double Pa) const;
  std::string conc_key(const std::string& base) const { return base + (field ? "_lb_ft2" : "_kg_m2"); }
  double conc(double kg_m2) const;
  std::string length_key(const std::string& base) const { return base + (field ? "_ft" : "_m"); }
  double length(double m) const;
  std::string small_key(const std::string& base) const { return base + (field ? "_in" : "_mm"); }
  double small(double m) const;

  // Prose: the value with `digits` significant digits and its unit ("50 MPa" or "7252 psi").
  std::string stress_text(double Pa, int digits = 4) const;
  std::string modulus_text(double Pa, int digits = 4) const;
  std::string conc_text(double kg_m2, int digits = 4) const;     ///< kg/m^2 or lb/ft^2
  std::string length_text(double m, int digits = 4) const;       ///< m or ft
  std::string small_text(double m, int digits = 3) const;        ///< mm or in
  std::string volume_text(double m3, int digits = 3) const;      ///< m3 or bbl
  std::string rate_text(double m3_s, int digits = 3) const;      ///< m3/min or bbl/min
  std::string density_text(double kg_m3, int digits = 4) const;  ///< kg/m3 or lb/gal (slurry loading)
};

}  // namespace chanfrac::design
