#pragma once
// Unit conversions at the edges (DESIGN.md §3). Inside chanfrac everything is SI.
// Names carry the unit: x_mm, x_MPa. 1 µm²·cm = 1e-14 m³; 1 D = 9.869233e-13 m²; 1 mD·ft = 3.008142e-16 m³.

namespace chanfrac::units {

inline constexpr double mm = 1e-3;                // m
inline constexpr double MPa = 1e6;                // Pa
inline constexpr double GPa = 1e9;                // Pa
inline constexpr double psi = 6894.757293168361;  // Pa
inline constexpr double darcy = 9.869233e-13;     // m²
inline constexpr double millidarcy = darcy * 1e-3;
inline constexpr double foot = 0.3048;              // m
inline constexpr double um2_cm = 1e-12 * 1e-2;      // µm²·cm in m³
inline constexpr double mD_ft = millidarcy * foot;  // mD·ft in m³
inline constexpr double minute = 60.0;              // s
// Field units (DESIGN.md §3), exact by definition unless noted.
inline constexpr double inch = 0.0254;                       // m
inline constexpr double pound = 0.45359237;                  // kg (avoirdupois)
inline constexpr double barrel = 0.158987294928;             // m³ (US oil barrel, 42 US gal)
inline constexpr double lb_per_ft2 = pound / (foot * foot);  // kg/m² (= 4.8824)
inline constexpr double Mpsi = 1e6 * psi;                    // Pa
inline constexpr double bbl_per_min = barrel / minute;       // m³/s

constexpr double m_from_mm(double v_mm) { return v_mm * mm; }
constexpr double mm_from_m(double v_m) { return v_m / mm; }
constexpr double Pa_from_MPa(double v_MPa) { return v_MPa * MPa; }
constexpr double MPa_from_Pa(double v_Pa) { return v_Pa / MPa; }
constexpr double Pa_from_GPa(double v_GPa) { return v_GPa * GPa; }
constexpr double GPa_from_Pa(double v_Pa) { return v_Pa / GPa; }
constexpr double Pa_from_psi(double v_psi) { return v_psi * psi; }
constexpr double psi_from_Pa(double v_Pa) { return v_Pa / psi; }
constexpr double um2_cm_from_m3(double K_m3) { return K_m3 / um2_cm; }
constexpr double mD_ft_from_m3(double K_m3) { return K_m3 / mD_ft; }
constexpr double m3_from_um2_cm(double K) { return K * um2_cm; }
constexpr double m3_from_mD_ft(double K) { return K * mD_ft; }
constexpr double darcy_from_m2(double k_m2) { return k_m2 / darcy; }
constexpr double m2_from_darcy(double k_D) { return k_D * darcy; }
constexpr double um2_from_m2(double k_m2) { return k_m2 * 1e12; }
constexpr double m2_from_um2(double k_um2) { return k_um2 * 1e-12; }

}  // namespace chanfrac::units
