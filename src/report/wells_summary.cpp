// The report's first screen: one row per well from the design's own Result (design::design_well with the
// bootstrap intervals and the production estimate), and the reasons and caveats under it. Nothing here
// computes a design quantity; numbers are printed with the digits their interval allows
// (design::with_interval).
#include <fmt/format.h>

#include <exception>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "design/design_text.hpp"
#include "design/uncertainty.hpp"
#include "model/units.hpp"
#include "report/figure.hpp"
#include "report/html_text.hpp"

namespace chanfrac::report::detail {

void design_wells(Context& cx, std::span<const wells::Well> wells) {
  design::Options o = cx.design_options;
  if (cx.o.replicates > 0) o.uncertainty = design::UncertaintyOptions{.replicates = cx.o.replicates};
  for (const auto& w : wells) {
    WellRow row{w.id, w.fracturing_type, std::nullopt, ""};
    try {
      row.result = design::design_well(cx.s, w, o);
    } catch (const surrogate::OutOfTable& e) {
      row.error = fmt::format("outside the response table: {}", e.what());
    } catch (const std::exception& e) {  // a bad value of the well: the report goes on without it
      row.error = e.what();
    }
    if (!row.error.empty())
      cx.summary.notes.push_back(fmt::format("Well {}: no design: {}", w.id, row.error));
    cx.summary.wells.push_back(std::move(row));
  }
}

namespace {

/// Short caveat flags of a design (the design's own flags; exit-4 style for a clamped read).
std::vector<std::string> flags(const design::Result& r, const design::OutUnits& u) {
  std::vector<std::string> f;
  if (r.extrapolated) f.push_back("CLAMPED at the table's edge (caveat: exit 4)");
  if (r.band_lo_at_table_edge || r.band_hi_at_table_edge) f.push_back("band clipped at the table's τ edge");
  if (r.default_concentration)
    f.push_back("default " + conc_text(u, design::default_concentration_kg_m2) + " (the paper's)");
  if (r.lambda < design::lambda_screen) f.push_back("λ below the 275 screen");
  if (r.pumped_in_band && !*r.pumped_in_band) f.push_back("pumped τ OUTSIDE the band");
  if (r.uncertainty && !r.uncertainty->spread_available) f.push_back("no seed spread: no intervals");
  if (r.production && !r.production->conventional.from_table) f.push_back("conventional pack analytical");
  if (!r.warnings.empty())
    f.push_back(fmt::format("{} warning{}", r.warnings.size(), r.warnings.size() > 1 ? "s" : ""));
  return f;
}

/// "v [lo, hi]" of design::with_interval with the interval on its own line, smaller.
std::string interval_cell(double v, const design::Interval* i, int fallback = 3) {
  const std::string s = esc(design::with_interval(v, i, fallback));
  const auto at = s.find(" [");
  return at == std::string::npos ? s : s.substr(0, at) + "<br><small>" + s.substr(at + 1) + "</small>";
}

/// "Largest control: …" of the well's tornado (tornado_wells.cpp), empty without one.
std::string largest_control(const Summary& sum, const std::string& id) {
  for (const auto& t : sum.well_tornado) {
    if (t.well != id || t.rows.empty()) continue;
    const WellTornadoRow& r = t.rows.front();
    return fmt::format(
        " Largest control at τ_rec: <b>{} {}</b> ({} → {}: K {:+.1f} % / {:+.1f} %; "
        "<a href=\"#wells_tornado\">tornado</a>).",
        esc(r.factor), esc(r.step), esc(r.low_text), esc(r.high_text),
        100.0 * (r.K_low_m3 / r.K_base_m3 - 1.0), 100.0 * (r.K_high_m3 / r.K_base_m3 - 1.0));
  }
  return {};
}

std::string well_row_html(const WellRow& w, const design::OutUnits& u) {
  if (!w.result) {
    return fmt::format(
        "<tr class=\"nodesign\"><td>{}<br><small>{}</small></td><td colspan=\"12\">no design: {}</td></tr>\n",
        esc(w.id), esc(w.type), esc(w.error));
  }
  const design::Result& r = *w.result;
  const design::Uncertainty* un =
      r.uncertainty && r.uncertainty->spread_available ? &*r.uncertainty : nullptr;
  std::string h =
      fmt::format("<tr id=\"well-{}\"><td>{}<br><small>{}</small></td>", esc(w.id), esc(w.id), esc(w.type));
  h += fmt::format("<td>{} {}<br><small>{}</small></td>", g(u.stress(r.conditions.stress_Pa)), stress_unit(u),
                   r.flowing_pressure_Pa ? "σ_hmin − p_wf" : "σ_hmin, no p_wf");
  h += r.conventional ? "<td>n/a</td>"
       : r.tau_pumped ? fmt::format("<td>{:.3f}{}</td>", *r.tau_pumped,
                                    r.pumped_in_band.value_or(false) ? "<br><small>in band</small>"
                                                                     : "<br><b>outside band</b>")
                      : "<td>–</td>";
  h += "<td>" + interval_cell(r.tau_star, un ? &un->tau_star : nullptr) + "</td>";
  h += "<td>" + interval_cell(r.band_lo, un ? &un->band_lo : nullptr) + " –</td><td>" +
       interval_cell(r.band_hi, un ? &un->band_hi : nullptr) + "</td>";
  const int rec_digits = un ? design::decimals_for_width(un->tau_star.width(), 3) : 3;
  h += fmt::format("<td><b>{:.{}f}</b></td>", r.tau_recommended, std::max(rec_digits, 0));
  h += r.at_pumped_period ? fmt::format("<td>{:.2f} / {:.2f}</td>", r.at_pumped_period->t_p_s / units::minute,
                                        r.at_pumped_period->t_f_s / units::minute)
                          : "<td>–</td>";
  const auto K = [&](double m3, bool field) {
    return field ? units::mD_ft_from_m3(m3) : units::um2_cm_from_m3(m3);
  };
  // K* in both units in one cell, and the production ratio next to it: the page's answers stay inside a
  // 1400-px window (the summary scrolls sideways beyond that).
  h += "<td>";
  for (const bool field : {false, true}) {
    design::Interval ki{};
    if (un) ki = {K(un->K_star_m3.lo, field), K(un->K_star_m3.hi, field)};
    h += field ? "<br><small>" + esc(design::with_interval(K(r.K_star_m3, field), un ? &ki : nullptr, 0)) +
                     " mD·ft</small>"
               : interval_cell(K(r.K_star_m3, field), un ? &ki : nullptr, 0);
  }
  h += "</td>";
  if (r.production) {
    const design::ProductionEstimate& e = *r.production;
    const design::ProductionPoint* ch = e.reference();
    // The conductivity ratio at the same reference τ (the production's), beside the production ratio.
    const double k_ratio = ch && e.conventional_point.K_m3 > 0.0 ? ch->K_m3 / e.conventional_point.K_m3 : 0.0;
    h += fmt::format("<td><b>{:.3g}</b><br><small>K ratio {}<br>conventional_source:<br>{}</small></td>",
                     e.ratio, k_ratio > 0.0 ? fmt::format("{:.3g}", k_ratio) : std::string("–"),
                     e.conventional.from_table ? "table" : "analytical fallback");
    h += fmt::format("<td>{}<br>{}</td><td>{}<br>{}</td>", ch ? fmt::format("{:.3g}", ch->fcd) : "–",
                     fmt::format("{:.3g}", e.conventional_point.fcd),
                     ch ? fmt::format("{:.3g}", ch->folds) : "–",
                     fmt::format("{:.3g}", e.conventional_point.folds));
  } else {
    h += "<td colspan=\"3\">no production estimate (see notes)</td>";
  }
  std::string fl;
  for (const auto& f : flags(r, u)) fl += (fl.empty() ? "" : "<br>") + esc(f);
  h += "<td class=\"flags\">" + (fl.empty() ? std::string("–") : fl) + "</td></tr>\n";
  return h;
}

}  // namespace

std::string wells_summary_html(const Summary& sum, const Options& o) {
  const design::OutUnits& u = o.units;
  if (sum.wells.empty()) {
    return "<p>No well file given (<code>--wells</code>): the report shows the table's parametric figures "
           "only. Give a well file for the per-well design.</p>\n";
  }
  std::string h = fmt::format(
      "<table class=\"summary\"><tr><th>well<br>type</th><th>closure<br>stress read</th><th>pumped "
      "τ</th>"
      "<th>τ* [interval]</th><th colspan=\"2\">band, K ≥ {} K*<br>lo – hi [intervals]</th><th>τ_rec</th>"
      "<th>t_p / t_f<br>at τ_rec [min]</th><th>K* [µm²·cm]<br><small>[mD·ft]</small></th><th>production "
      "ratio J/J0<br>(K ratio)<br>channel / "
      "conventional</th><th>F_CD<br>channel<br>conventional</th><th>folds "
      "J/J0<br>channel<br>"
      "conventional</th><th>caveats</th></tr>\n",
      g(o.band_fraction));
  for (const auto& w : sum.wells) h += well_row_html(w, u);
  h += "</table>\n";
  const auto* first = [&]() -> const design::Result* {
    for (const auto& w : sum.wells)
      if (w.result) return &*w.result;
    return nullptr;
  }();
  if (first) {
    h += fmt::format("<p class=\"rule\"><b>τ_rec rule</b>: {}.", esc(first->recommendation_rule));
    if (first->uncertainty) {
      h += fmt::format(" <b>Intervals</b>: {:.0f} % of {} replicates, {}; digits no finer than the interval.",
                       100.0 * first->uncertainty->coverage, first->uncertainty->replicates,
                       esc(first->uncertainty->method));  // the one that ran (per-seed or parametric)
    }
    h += sum.table_has_conventional
             ? " <b>Conventional reference</b>: the table's (a uniform layer of the same proppant mass "
               "from the campaign; conventional_source: table)."
             : " <b>Conventional reference</b>: none in this table, so every well's conventional pack is the "
               "analytical fallback (a uniform layer with the table's pillar porosity; conventional_source: "
               "analytical fallback).";
    h +=
        " t_p / t_f: τ_rec split over the well's pumped period t_p + t_f. Production: Cinco-Ley F_CD = "
        "K/(k x_f), folds of increase at pseudo-steady state (DESIGN §10); the field's Shengli channel wells "
        "produced 2.6–2.9× the conventional wells' oil (the paper's Fig. 24, quoted).</p>\n";
  }
  h += "<details open><summary>Why τ_rec, the control that matters most, and each well's caveats</summary>"
       "<ul class=\"reasons\">\n";
  for (const auto& w : sum.wells) {
    if (!w.result) continue;
    const design::Result& r = *w.result;
    h += fmt::format("<li><b>{}</b>: τ_rec {:.3g} — {}. Table read at {}.", esc(w.id), r.tau_recommended,
                     esc(r.recommendation_reason), esc(r.stress_basis));
    h += largest_control(sum, w.id);
    if (r.production) {
      h += fmt::format(" Conventional pack: {}.",
                       r.production->conventional.from_table
                           ? "the table's conventional reference (conventional_source: table)"
                           : "analytical fallback (" + esc(r.production->conventional.note) + ")");
    }
    for (const auto& m : r.warnings) h += " <span class=\"warn\">Warning: " + esc(m) + "</span>";
    h += "</li>\n";
  }
  h += "</ul></details>\n";
  return h;
}

std::string pump_schedule_html(const Summary& sum) {
  std::string rows;
  for (const auto& w : sum.wells) {
    if (!w.result || w.result->cycles.empty()) continue;
    std::string last;
    for (const design::PumpStage& s : design::pump_stages(w.result->cycles)) {
      const bool first = s.cycle != last;
      rows += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.2f}</td><td>{:.2f}</td><td>{:.1f}</td>"
          "<td>{:.0f}</td><td>{:.0f}</td></tr>\n",
          first && last.empty() ? esc(w.id) : "", first ? esc(s.cycle) : "",
          first ? fmt::format("{:.3f}", s.tau) : "", esc(s.pulse), s.duration_s / units::minute, s.volume_m3,
          s.volume_m3 / units::barrel, s.proppant_kg, s.proppant_kg / units::pound);
      last = s.cycle;
    }
    rows += fmt::format("<tr><td colspan=\"9\" class=\"assume\"><small>{}: {}</small></td></tr>\n", esc(w.id),
                        esc(w.result->cycle_assumptions));
  }
  if (rows.empty()) {
    return "<p>No pump schedule: no well gives its pulse times and a pump rate (<code>t_p_min</code>, "
           "<code>t_f_min</code>, <code>pump_rate_m3_min</code> or its range).</p>\n";
  }
  return "<table class=\"stages\"><tr><th>well</th><th>cycle</th><th>τ</th><th>pulse</th><th>min</th>"
         "<th>volume [m³]</th><th>volume [bbl]</th><th>proppant [kg]</th><th>proppant [lb]</th></tr>\n" +
         rows + "</table>\n";
}

}  // namespace chanfrac::report::detail
