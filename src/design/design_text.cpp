// Text of a design run (design_text.hpp).
#include "design/design_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "design/recommend.hpp"
#include "design/uncertainty.hpp"
#include "model/units.hpp"

namespace chanfrac::design {
namespace {

double um2cm(double K) { return units::um2_cm_from_m3(K); }
double minutes(double s) { return s / units::minute; }

/// v rounded to `decimals` places (negative: to tens, hundreds, ...), as text.
std::string fixed(double v, int decimals) {
  if (decimals >= 0) return fmt::format("{:.{}f}", v, decimals);
  const double step = std::pow(10.0, -decimals);
  return fmt::format("{:.0f}", std::round(v / step) * step);
}

std::string pumped_text(const Result& r) {
  if (r.conventional) return "n/a (conventional)";
  if (!r.tau_pumped) return "not given";
  return fmt::format("{:.3f} ({})", *r.tau_pumped, *r.pumped_in_band ? "in band" : "OUTSIDE band");
}

/// τ_rec with the digits of τ*'s interval (it is as uncertain as τ*).
std::string tau_rec_text(const Result& r) {
  const int d = r.uncertainty ? decimals_for_width(r.uncertainty->tau_star.width(), 3) : 3;
  return fixed(r.tau_recommended, d);
}

/// Per well: x_f, F_CD and folds J/J0 of the channel design (at the reference τ) and of the conventional
/// pack, the production ratio and where the conventional pack came from.
std::string production_summary(const std::vector<DesignedWell>& done, const OutUnits& u) {
  std::string out = fmt::format("\n{:<12} {:>6} {:>9} {:>9} {:>11} {:>8} {:>9} {:>8}  {}\n", "production",
                                "tau", u.field ? "x_f_ft" : "x_f_m", "F_CD", "F_CD_conv", "J/J0", "J/J0_conv",
                                "ratio", "conventional_source");
  for (const auto& d : done) {
    if (!d.result.production) {
      out += fmt::format("{:<12} none (see the well's notes)\n", d.well->id);
      continue;
    }
    const ProductionEstimate& e = *d.result.production;
    const ProductionPoint* ch = e.reference();
    out += fmt::format("{:<12} {:>6.3f} {:>9.0f} {:>9.3g} {:>11.3g} {:>8.3g} {:>9.3g} {:>8.3g}  {}\n",
                       d.well->id, e.reference_tau, u.length(e.half_length_m), ch ? ch->fcd : std::nan(""),
                       e.conventional_point.fcd, ch ? ch->folds : std::nan(""), e.conventional_point.folds,
                       e.ratio, e.conventional.from_table ? "table" : "analytical fallback");
  }
  return out;
}

std::string summary(const std::vector<DesignedWell>& done, const OutUnits& u) {
  std::string out =
      fmt::format("{:<12} {:<12} {:>7} {:>6} {:>6} {:>19} {:>19} {:>19} {:>18} {:>22} {:>7} {:>20}\n", "well",
                  "type", u.field ? "sig_psi" : "sig_MPa", u.field ? "E_Mpsi" : "E_GPa", "lambda",
                  "tau* [interval]", "band lo [interval]", "band hi [interval]", "K*_um2.cm [int.]",
                  "K*_mD.ft [int.]", "tau_rec", "pumped tau");
  for (const auto& d : done) {
    const Result& r = d.result;
    const Uncertainty* un = r.uncertainty ? &*r.uncertainty : nullptr;
    const std::string lo =
        with_interval(r.band_lo, un ? &un->band_lo : nullptr) + (r.band_lo_at_table_edge ? "*" : "");
    const std::string hi =
        with_interval(r.band_hi, un ? &un->band_hi : nullptr) + (r.band_hi_at_table_edge ? "*" : "");
    Interval k_um2{}, k_mdft{};
    if (un) k_um2 = {um2cm(un->K_star_m3.lo), um2cm(un->K_star_m3.hi)};
    if (un) k_mdft = {units::mD_ft_from_m3(un->K_star_m3.lo), units::mD_ft_from_m3(un->K_star_m3.hi)};
    out += fmt::format(
        "{:<12} {:<12} {:>7.1f} {:>6.2f} {:>6.0f} {:>19} {:>19} {:>19} {:>18} {:>22} {:>7} {:>20}\n",
        d.well->id, d.well->fracturing_type, u.stress(r.conditions.stress_Pa),
        u.modulus(r.conditions.modulus_Pa), r.lambda, with_interval(r.tau_star, un ? &un->tau_star : nullptr),
        lo, hi, with_interval(um2cm(r.K_star_m3), un ? &k_um2 : nullptr, 0),
        with_interval(units::mD_ft_from_m3(r.K_star_m3), un ? &k_mdft : nullptr, -3), tau_rec_text(r),
        pumped_text(r));
  }
  out += production_summary(done, u);
  const bool clipped = std::any_of(done.begin(), done.end(), [](const DesignedWell& d) {
    return d.result.band_lo_at_table_edge || d.result.band_hi_at_table_edge;
  });
  if (clipped) out += "(* band edge clipped at the table's tau limit)\n";
  return out;
}

std::string stability_rows(const Result& r) {
  std::string out = fmt::format("   {:<13} {:>7} {:>9} {:>10} {:>6} {:>14} {:>17}\n", "", "tau", "K_um2.cm",
                                "K_mD.ft", "K/K*", "bond failures", "height retention");
  auto row = [&](const char* name, const CurvePoint& p) {
    out += fmt::format("   {:<13} {:>7.3f} {:>9.4g} {:>10.4g} {:>6.3f} {:>13.1f}% {:>16.1f}%{}\n", name,
                       p.tau, um2cm(p.k.K), units::mD_ft_from_m3(p.k.K), p.k.K / r.K_star_m3,
                       100.0 * p.bond_failure_fraction, 100.0 * p.height_retention,
                       p.extrapolated ? "  (extrapolated)" : "");
  };
  row("band lo", r.at_lo);
  row("tau*", r.at_star);
  row("recommended", r.at_recommended);
  row("band hi", r.at_hi);
  if (r.at_pumped) row("pumped", *r.at_pumped);
  return out;
}

std::string uncertainty_line(const Result& r) {
  if (!r.uncertainty) return "";
  const Uncertainty& u = *r.uncertainty;
  if (!u.spread_available) {
    return "   intervals: none (the table has one seed per node, no seed spread to propagate)\n";
  }
  Interval k{um2cm(u.K_star_m3.lo), um2cm(u.K_star_m3.hi)};
  return fmt::format(
      "   intervals ({:.0f} % of {} bootstrap replicates over the seed spread): tau* {}; band lo {}; "
      "band hi {}; K* {} um2.cm\n",
      100.0 * u.coverage, u.replicates, with_interval(r.tau_star, &u.tau_star),
      with_interval(r.band_lo, &u.band_lo), with_interval(r.band_hi, &u.band_hi),
      with_interval(um2cm(r.K_star_m3), &k, 0));
}

std::string cycle_rows(const Result& r) {
  if (r.cycles.empty()) return "";
  std::string out = fmt::format("   pump schedule, one cycle per row pair ({}):\n", r.cycle_assumptions);
  out += fmt::format("     {:<12} {:>6} {:<9} {:>7} {:>8} {:>8} {:>12} {:>12}\n", "cycle", "tau", "pulse",
                     "min", "m3", "bbl", "proppant_kg", "proppant_lb");
  std::string last;
  for (const PumpStage& s : pump_stages(r.cycles)) {
    const bool first = s.cycle != last;
    last = s.cycle;
    out += fmt::format("     {:<12} {:>6} {:<9} {:>7.2f} {:>8.2f} {:>8.1f} {:>12.0f} {:>12.0f}\n",
                       first ? s.cycle : "", first ? fmt::format("{:.3f}", s.tau) : "", s.pulse,
                       minutes(s.duration_s), s.volume_m3, s.volume_m3 / units::barrel, s.proppant_kg,
                       s.proppant_kg / units::pound);
  }
  if (r.cycles.size() == 2 && r.at_pumped) {
    const PumpCycle& p = r.cycles[0];
    const PumpCycle& q = r.cycles[1];
    out += fmt::format("     recommended vs pumped: proppant per cycle {:+.0f} %, K {:+.1f} %\n",
                       100.0 * (q.proppant_kg / p.proppant_kg - 1.0),
                       100.0 * (r.at_recommended.k.K / r.at_pumped->k.K - 1.0));
  }
  return out;
}

std::string production_rows(const Result& r, const OutUnits& u) {
  if (!r.production) return "";
  const ProductionEstimate& e = *r.production;
  const char* len = u.field ? "ft" : "m";
  std::string out = fmt::format(
      "   production (k = {:.3g} mD, x_f = {:.0f} {} {}; r_e = {:.4g} {}, r_w = {:.3g} {}; Cinco-Ley F_CD, "
      "folds J/J0 at pseudo-steady state):\n",
      e.permeability_m2 / units::millidarcy, u.length(e.half_length_m), len,
      e.half_length_basis == "given" ? "(given)" : "(estimated)", u.length(e.drainage.drainage_radius), len,
      u.length(e.drainage.wellbore_radius), len);
  if (e.half_length_basis != "given") out += fmt::format("     x_f {}\n", e.half_length_basis);
  if (e.half_length_m > 0.5 * e.drainage.drainage_radius) {
    out += fmt::format(
        "     note: x_f / r_e = {:.2f} > 0.5: the pseudo-radial folds-of-increase picture is at its limit "
        "(set r_e with --drainage-radius-m)\n",
        e.half_length_m / e.drainage.drainage_radius);
  }
  out += fmt::format("     {:<13} {:>6} {:>10} {:>11} {:>9} {:>9} {:>7}\n", "", "tau", "K_um2.cm", "K_mD.ft",
                     "F_CD", u.field ? "r_w'_ft" : "r_w'_m", "J/J0");
  auto row = [&out, &u](const ProductionPoint& p) {
    out +=
        fmt::format("     {:<13} {:>6.3f} {:>10.4g} {:>11.4g} {:>9.3g} {:>9.3g} {:>7.2f}\n", p.label, p.tau,
                    um2cm(p.K_m3), units::mD_ft_from_m3(p.K_m3), p.fcd, u.length(p.rw.radius), p.folds);
  };
  for (const auto& p : e.channel) row(p);
  row(e.conventional_point);
  const auto& c = e.conventional;
  out += fmt::format(
      "     conventional: {} - a uniform layer of the same proppant mass {:.3g} {} (c tau/(1+tau) at tau "
      "{:.3f}), porosity {:.3f}, thickness {:.3g} {}, K = k_p(phi) w (Eq. 6)\n",
      c.from_table ? "the table's conventional reference"
                   : "ANALYTICAL FALLBACK (" +
                         (c.note.empty() ? "the table has no conventional reference" : c.note) + ")",
      u.conc(c.areal_mass_kg_m2), u.field ? "lb/ft^2" : "kg/m^2", e.reference_tau, c.porosity,
      u.small(c.thickness_m), u.field ? "in" : "mm");
  out += fmt::format("     production ratio channel / conventional (J/J0 at tau {:.3f}): {:.2f}{}\n",
                     e.reference_tau, e.ratio, c.from_table ? "" : " (analytical conventional pack)");
  return out;
}

std::string stress_lines(const Result& r, const OutUnits& u) {
  std::string out = fmt::format("   table read at {}\n", r.stress_basis);
  if (r.pore_pressure_Pa) {
    const Interval& p = *r.pore_pressure_Pa;
    const int d = u.field ? 0 : 1;
    const std::string lo = fixed(u.stress(p.lo), d), hi = fixed(u.stress(p.hi), d);
    out += fmt::format("   implied initial pore pressure {} {} (depth x pressure coefficient x g)\n",
                       p.width() > 0.0 ? lo + "-" + hi : lo, u.field ? "psi" : "MPa");
  }
  return out;
}

std::string well_block(const DesignedWell& d, const OutUnits& u) {
  const Result& r = d.result;
  const wells::Well& w = *d.well;
  std::string out =
      fmt::format("\n== {} (line {}, {}{}): mesh {}, c = {:.4g} {}{}\n", w.id, w.line, w.fracturing_type,
                  r.conventional ? ": designed at its conditions; pumped tau not applicable" : "",
                  r.conditions.mesh, u.conc(r.conditions.concentration_kg_m2), u.field ? "lb/ft^2" : "kg/m^2",
                  r.default_concentration ? " (default)" : "");
  out += stress_lines(r, u);
  out += stability_rows(r);
  out += uncertainty_line(r);
  out += fmt::format("   recommended tau {}: {}\n", tau_rec_text(r), r.recommendation_reason);
  if (r.at_pumped_period) {
    out += fmt::format(
        "   at the pumped period t_p + t_f = {:.2f} min: recommended t_p = {:.2f} min, t_f = {:.2f} min\n",
        minutes(r.at_pumped_period->t_tot_s), minutes(r.at_pumped_period->t_p_s),
        minutes(r.at_pumped_period->t_f_s));
  }
  out += cycle_rows(r);
  if (r.schedule) {
    const auto& s = *r.schedule;
    out += fmt::format(
        "   pulse schedule (Eqs. 2-4) at tau = {:.3f}: r = {}, l = {}, t_p = {:.3g} s, t_f = {:.3g} s, "
        "period {:.3g} s\n",
        s.tau, u.small_text(s.pillar_radius_m), u.small_text(s.spacing_m), s.t_p_s, s.t_f_s, s.t_tot_s);
  }
  out += production_rows(r, u);
  for (const auto& m : r.warnings) out += fmt::format("   warning: {}\n", m);
  for (const auto& m : r.notes) out += fmt::format("   note: {}\n", m);
  return out;
}

}  // namespace

std::string with_interval(double v, const Interval* i, int fallback) {
  if (!i || !(i->width() > 0.0)) return fixed(v, fallback);
  const int d = decimals_for_width(i->width(), fallback);
  return fixed(v, d) + " [" + fixed(i->lo, d) + ", " + fixed(i->hi, d) + "]";
}

std::string design_text(const DesignRun& run, const std::string& table_line) {
  std::string out = fmt::format("chanfrac design: {} wells designed, {} rejected\n", run.designed.size(),
                                run.rejected.size());
  out += fmt::format("table: {}\n", table_line);
  out += fmt::format("band: K >= {} K(tau*); recommended tau rule: {}\n", run.band_fraction,
                     run.recommendation_rule);
  out += fmt::format("conventional reference: {}\n", conventional_reference_text(run));
  const auto with_intervals =
      std::find_if(run.designed.begin(), run.designed.end(),
                   [](const DesignedWell& d) { return d.result.uncertainty.has_value(); });
  if (with_intervals != run.designed.end()) {
    out += fmt::format("intervals: {}\n", with_intervals->result.uncertainty->method);
  }
  out += "\n";
  if (!run.designed.empty()) out += summary(run.designed, run.units);
  for (const auto& d : run.designed) out += well_block(d, run.units);
  if (!run.rejected.empty()) {
    out += fmt::format("\nRejected wells ({}):\n", run.rejected.size());
    for (const auto& x : run.rejected) out += fmt::format("  {}\n", x.message);
  }
  return out;
}

}  // namespace chanfrac::design
