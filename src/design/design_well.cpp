// Design for a well of a well file (design.hpp): the τ design at the well's conditions plus what the
// well's own columns add — pumped τ against the band, the pulse split at the pumped period, pump cycles
// with their proppant, the Eqs. 2–4 schedule.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "design/cycles.hpp"
#include "design/design.hpp"
#include "design/production.hpp"
#include "design/well_production.hpp"
#include "model/pulse.hpp"
#include "model/units.hpp"
#include "text/number.hpp"

namespace chanfrac::design {

namespace {

std::string fmt_num(double v, int precision = 4) { return text::significant(v, precision); }

/// Pumped τ against the band, its K and stability, and τ_rec's split of the pumped period.
void pumped_part(const surrogate::Surrogate& s, const wells::Well& w, const Conditions& c, const Options& o,
                 Result& r) {
  r.tau_pumped = w.tau_pumped();
  if (!r.tau_pumped) return;
  r.pumped_in_band = *r.tau_pumped >= r.band_lo && *r.tau_pumped <= r.band_hi;
  const auto& taus = s.table().axes.tau;
  if (*r.tau_pumped >= taus.front() && *r.tau_pumped <= taus.back()) {
    r.at_pumped = evaluate_at(s, c, *r.tau_pumped, o);
  } else {
    r.notes.push_back("pumped tau " + fmt_num(*r.tau_pumped) + " lies outside the table's tau range [" +
                      fmt_num(taus.front()) + ", " + fmt_num(taus.back()) + "]");
  }
  if (w.tau_reported && std::abs(*w.tau_reported - *r.tau_pumped) > 0.01) {
    r.warnings.push_back("reported tau " + fmt_num(*w.tau_reported) +
                         " differs from t_p/t_f = " + fmt_num(*r.tau_pumped));
  }
  if (r.uncertainty && r.uncertainty->spread_available && *r.tau_pumped >= r.uncertainty->tau_star.lo &&
      *r.tau_pumped <= r.uncertainty->tau_star.hi) {
    r.notes.push_back("pumped tau " + fmt_num(*r.tau_pumped, 3) + " lies inside the interval of tau* [" +
                      fmt_num(r.uncertainty->tau_star.lo, 2) + ", " + fmt_num(r.uncertainty->tau_star.hi, 2) +
                      "]: the table cannot tell it from the optimum");
  }
  const double period = *w.t_p_s + *w.t_f_s;
  const double tr = r.tau_recommended;
  r.at_pumped_period = PulseTimes{tr * period / (1.0 + tr), period / (1.0 + tr), period};
}

/// Pump cycles (cycles.hpp) at the pumped and the recommended τ over the pumped period (else the
/// schedule's), when a pump rate is known; assumptions said in notes.
void cycles_part(const surrogate::Surrogate& s, const wells::Well& w, const Conditions& c, const Options& o,
                 Result& r) {
  std::optional<double> Q = w.pump_rate_m3_per_s;
  std::string q_note = "the well's pump rate";
  if (!Q && w.pump_rate_lo_m3_per_s && w.pump_rate_hi_m3_per_s) {
    Q = 0.5 * (*w.pump_rate_lo_m3_per_s + *w.pump_rate_hi_m3_per_s);
    q_note = "the middle of the well's pump-rate range";
  }
  std::optional<double> period;
  if (r.at_pumped_period) period = r.at_pumped_period->t_tot_s;
  if (!period && r.schedule) period = r.schedule->t_tot_s;
  if (!Q || !period) return;
  const double w0 = w.initial_aperture_m.value_or(s.table().provenance.initial_pillar_height_m);
  const std::string w0_note =
      w.initial_aperture_m ? "the well's initial aperture" : "the table's pillar height h0";
  if (r.tau_pumped)
    r.cycles.push_back(pump_cycle("pumped", *r.tau_pumped, *period, *Q, c.concentration_kg_m2, w0));
  r.cycles.push_back(pump_cycle("recommended", r.tau_recommended, *period, *Q, c.concentration_kg_m2, w0));
  const OutUnits& u = o.units;
  r.cycle_assumptions = "Q = " + u.rate_text(*Q) + " (" + q_note + "), w0 = " + u.small_text(w0) + " (" +
                        w0_note + "), proppant per cycle c Q t_p / w0 (Eq. 2; slurry loading c/w0 = " +
                        u.density_text(c.concentration_kg_m2 / w0) + ")";
}

/// Pulse schedule, Eqs. 2–4: needs Q, N, η, w0 and one of r / t_tot.
void schedule_part(const wells::Well& w, Result& r) {
  std::vector<std::string> missing;
  if (!w.pump_rate_m3_per_s) missing.emplace_back("pump_rate_m3_min");
  if (!w.perforations) missing.emplace_back("perforations");
  if (!w.perforation_efficiency) missing.emplace_back("perforation_efficiency");
  if (!w.initial_aperture_m) missing.emplace_back("initial_aperture_mm");
  if (!w.pillar_radius_m && !w.pulse_period_s) missing.emplace_back("pillar_radius_mm or pulse_period_min");
  if (missing.empty()) {
    const model::PumpSetup pump{*w.pump_rate_m3_per_s, *w.perforations, *w.perforation_efficiency,
                                *w.initial_aperture_m};
    r.schedule = model::pulse_schedule(r.tau_recommended, pump, w.pillar_radius_m, w.pulse_period_s);
  } else {
    std::string m = "no pulse schedule (Eqs. 2-4): the well does not give ";
    for (std::size_t k = 0; k < missing.size(); ++k) m += (k ? ", " : "") + missing[k];
    r.notes.push_back(m);
  }
}

/// The stress the table is read at: σ_eff = σ_hmin − p_wf with p_wf given, else σ_hmin (the paper's). The
/// basis names it in the chosen units and in the other (a field engineer checks the MPa the table holds).
double closure_stress(const wells::Well& w, const OutUnits& u, std::string& basis) {
  const OutUnits other{!u.field};
  if (w.flowing_pressure_Pa) {
    const double s = effective_closure_stress(w.min_horizontal_stress_Pa, *w.flowing_pressure_Pa);
    basis = "effective closure stress sigma_eff = sigma_hmin - p_wf = " +
            u.stress_text(w.min_horizontal_stress_Pa) + " - " + u.stress_text(*w.flowing_pressure_Pa) +
            " = " + u.stress_text(s) + " (" + other.stress_text(s) + ")";
    return s;
  }
  basis = "sigma_hmin = " + u.stress_text(w.min_horizontal_stress_Pa) + " (" +
          other.stress_text(w.min_horizontal_stress_Pa) +
          "; the paper's choice; give bottomhole_flowing_pressure to read the table at sigma_hmin - p_wf)";
  return w.min_horizontal_stress_Pa;
}

/// Initial pore pressure ρ_eq g z at mid-depth over the well's pressure-coefficient range; warned when
/// it reaches σ_hmin (closure stress at or below pore pressure: the well's numbers disagree).
void pore_pressure_part(const wells::Well& w, const OutUnits& u, Result& r) {
  const auto& lo = w.pressure_coefficient_lo_g_cm3;
  const auto& hi = w.pressure_coefficient_hi_g_cm3;
  if (!(w.depth_top_m || w.depth_bottom_m) || !(lo || hi)) return;
  const double z = w.depth_top_m && w.depth_bottom_m ? 0.5 * (*w.depth_top_m + *w.depth_bottom_m)
                                                     : w.depth_top_m.value_or(w.depth_bottom_m.value_or(0.0));
  // The well reader keeps the coefficient in g/cm³ (its column's unit): ×1000 for kg/m³.
  const double p_lo = initial_pore_pressure(z, 1000.0 * lo.value_or(*hi));
  const double p_hi = initial_pore_pressure(z, 1000.0 * hi.value_or(*lo));
  r.pore_pressure_Pa = Interval{std::min(p_lo, p_hi), std::max(p_lo, p_hi)};
  const double sh = w.min_horizontal_stress_Pa;
  if (r.pore_pressure_Pa->hi >= sh) {
    // Built by appending (GCC 12's -Wrestrict misfires on "literal" + std::string&&).
    std::string m = "implied pore pressure ";
    const char* unit = u.field ? "psi" : "MPa";
    const int digits = u.field ? 4 : 3;  // psi: 7629, not 7.63e+03
    m += fmt_num(u.stress(r.pore_pressure_Pa->lo), digits);
    if (p_lo != p_hi) {
      m += '-';
      m += fmt_num(u.stress(r.pore_pressure_Pa->hi), digits);
    }
    m += ' ';
    m += unit;
    m += " (pressure coefficient x g x mid-depth ";
    m += u.length_text(z, 5);
    m += r.pore_pressure_Pa->lo >= sh ? ") reaches" : ") may reach";
    m += " sigma_hmin = ";
    m += u.stress_text(sh, digits);
    m += ": a closure stress at or below the pore pressure cannot hold a fracture closed; check "
         "min_horizontal_stress and the pressure coefficient";
    r.warnings.push_back(m);
  }
}

}  // namespace

Result design_well(const surrogate::Surrogate& s, const wells::Well& w, const Options& o) {
  std::string basis;
  const double sigma = closure_stress(w, o.units, basis);
  const Conditions c{w.mesh, w.concentration_kg_m2.value_or(default_concentration_kg_m2), w.modulus_Pa,
                     sigma};
  Result r = design(s, c, o);
  r.min_horizontal_stress_Pa = w.min_horizontal_stress_Pa;
  r.flowing_pressure_Pa = w.flowing_pressure_Pa;
  r.stress_basis = basis;
  for (const auto& e : w.unit_echoes) r.notes.push_back("input converted: " + e);
  pore_pressure_part(w, o.units, r);
  r.conventional = w.conventional();
  if (!w.concentration_kg_m2) {
    r.default_concentration = true;
    r.warnings.push_back("no proppant concentration given: using " +
                         o.units.conc_text(default_concentration_kg_m2) + " (the paper's base case)");
  }
  if (w.lambda_reported) {
    const double rel = std::abs(*w.lambda_reported - r.lambda) / r.lambda;
    if (rel > lambda_report_tolerance) {
      r.warnings.push_back("reported lambda " + fmt_num(*w.lambda_reported) + " differs from E/sigma = " +
                           fmt_num(r.lambda) + " by " + fmt_num(100.0 * rel, 3) + " % (> " +
                           fmt_num(100.0 * lambda_report_tolerance) + " %): check E and sigma units");
    }
  }
  if (!r.conventional) pumped_part(s, w, c, o, r);
  schedule_part(w, r);
  if (!r.conventional) cycles_part(s, w, c, o, r);
  std::string why_not;
  r.production = estimate_production(s, w, r, o, o.drainage, why_not);
  if (!r.production) r.notes.push_back(why_not);
  return r;
}

}  // namespace chanfrac::design
