// The per-well tornado of the report: for each designed well, the factors the engineer controls — the
// time ratio τ, the proppant mesh and the concentration c — moved down and up around the well's design
// (the well's σ and E held: the engineer does not choose them), K read at τ_rec by design::evaluate_at
// (the design's own chain). Rows sorted by effect, largest first: the top row is the choice that
// matters most for this well.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "model/units.hpp"
#include "report/figure.hpp"
#include "report/html_text.hpp"

namespace chanfrac::report {

double well_tornado_effect(const WellTornadoRow& r) {
  return std::max(std::abs(r.K_high_m3 - r.K_base_m3), std::abs(r.K_low_m3 - r.K_base_m3));
}

}  // namespace chanfrac::report

namespace chanfrac::report::detail {

namespace {

/// K at the conditions and τ (the design's evaluation, the report's clamp option).
double K_at(Context& cx, const design::Conditions& c, double tau) {
  return design::evaluate_at(cx.s, c, tau, cx.design_options).k.K;
}

/// The mesh row: the table's meshes either side of the well's in sieve d_ave (an edge stays at the base).
std::optional<WellTornadoRow> mesh_row(Context& cx, const design::Result& r, double K0) {
  std::vector<std::pair<double, std::string>> meshes;
  for (const auto& m : cx.ax.mesh) meshes.emplace_back(design::analytic_d_ave_m(cx.s, m.label), m.label);
  if (meshes.size() < 2) return std::nullopt;
  std::sort(meshes.begin(), meshes.end());
  const auto at = std::find_if(meshes.begin(), meshes.end(),
                               [&r](const auto& m) { return m.second == r.conditions.mesh; });
  if (at == meshes.end()) return std::nullopt;
  const auto i = static_cast<std::size_t>(at - meshes.begin());
  const auto& lo = meshes[i == 0 ? 0 : i - 1];
  const auto& hi = meshes[std::min(i + 1, meshes.size() - 1)];
  design::Conditions cl = r.conditions, ch = r.conditions;
  cl.mesh = lo.second;
  ch.mesh = hi.second;
  WellTornadoRow row{"mesh",
                     "± one table mesh",
                     lo.first,
                     hi.first,
                     lo.second,
                     hi.second,
                     K_at(cx, cl, r.tau_recommended),
                     K_at(cx, ch, r.tau_recommended),
                     K0,
                     ""};
  if (i == 0 || i + 1 == meshes.size()) row.note = "the well's mesh is the table's finest or coarsest";
  return row;
}

WellTornado well_tornado(Context& cx, const WellRow& w, const design::Result& r) {
  WellTornado t{w.id, r.tau_recommended, {}};
  const double K0 = r.at_recommended.k.K;
  if (cx.ax.tau.size() >= 2) {
    for (const FactorStep& st : factor_steps(cx.ax.tau, r.tau_recommended)) {
      t.rows.push_back({"τ", st.label, st.lo, st.hi, g(st.lo), g(st.hi), K_at(cx, r.conditions, st.lo),
                        K_at(cx, r.conditions, st.hi), K0, st.note});
    }
  }
  if (auto m = mesh_row(cx, r, K0)) t.rows.push_back(*m);
  if (cx.ax.concentration_kg_m2.size() >= 2) {
    for (const FactorStep& st : factor_steps(cx.ax.concentration_kg_m2, r.conditions.concentration_kg_m2)) {
      design::Conditions lo = r.conditions, hi = r.conditions;
      lo.concentration_kg_m2 = st.lo;
      hi.concentration_kg_m2 = st.hi;
      const auto shown = [&cx](double c) { return g(cx.u.conc(c)) + (cx.u.field ? " lb/ft²" : " kg/m²"); };
      t.rows.push_back({"c", st.label, st.lo, st.hi, shown(st.lo), shown(st.hi),
                        K_at(cx, lo, r.tau_recommended), K_at(cx, hi, r.tau_recommended), K0, st.note});
    }
  }
  std::stable_sort(t.rows.begin(), t.rows.end(), [](const WellTornadoRow& x, const WellTornadoRow& y) {
    return well_tornado_effect(x) > well_tornado_effect(y);
  });
  return t;
}

double pct(double v, double v0) { return 100.0 * (v - v0) / v0; }

}  // namespace

void figure_wells_tornado(Context& cx) {
  if (cx.summary.wells.empty()) return;
  const std::string title = "Wells: tornado of the factors the engineer controls (τ, mesh, c) at τ_rec";
  build(cx, "wells_tornado", title, [&](FigureData& f) -> std::optional<std::string> {
    std::string left_out;
    cx.summary.well_tornado.clear();
    for (const auto& w : cx.summary.wells) {
      if (!w.result) {
        left_out += fmt::format(" {}: {}.", w.id, w.error);
        continue;
      }
      const design::Result& r = *w.result;
      WellTornado t = well_tornado(cx, w, r);
      if (t.rows.empty()) continue;
      Panel p;
      p.title = fmt::format("{}: K at τ_rec = {} is {} {}", w.id, g(r.tau_recommended),
                            g(K_shown(cx.u, r.at_recommended.k.K)), K_unit(cx.u));
      p.x_label = "Change of K from the well's design [%]";
      p.bar_titles = {"factor low", "factor high"};
      for (const auto& row : t.rows) {
        const std::string label = fmt::format("{} {}", row.factor, row.step);
        p.bars.push_back({label, {pct(row.K_low_m3, row.K_base_m3), pct(row.K_high_m3, row.K_base_m3)}});
        const std::string Kq = "K_" + K_key(cx.u);
        for (const auto& [side, K, v] : {std::tuple{"low", row.K_low_m3, row.low_value},
                                         std::tuple{"high", row.K_high_m3, row.high_value}}) {
          const std::string series = fmt::format("{} {}", label, side);
          f.rows.push_back({w.id, series, std::nullopt, "factor_value_SI", v});
          f.rows.push_back({w.id, series, std::nullopt, Kq, K_shown(cx.u, K)});
          f.rows.push_back({w.id, series, std::nullopt, "K_change_pct", pct(K, row.K_base_m3)});
        }
      }
      sort_by_effect(p.bars);  // the same order as t.rows (effects in % of one base)
      f.plot.panels.push_back(std::move(p));
      cx.summary.well_tornado.push_back(std::move(t));
    }
    if (f.plot.panels.empty()) return "no well has a design:" + left_out;
    f.plot.panel_height_px = 300;
    f.caption = fmt::format(
        "Read: for each well, the top bar is the choice that moves its conductivity most; a bar near zero "
        "is a choice the design is insensitive to. Each factor the engineer controls is moved down and up "
        "around the well's design, the others held at the design (the well's closure stress and rock modulus "
        "are not choices and stay fixed): τ by ±10 % and by one table τ step around τ_rec, the mesh to the "
        "table's next finer and coarser mesh, the concentration c by ±10 % and by one table step (each "
        "clamped to the table's range); bars are the change of K at τ_rec (design::evaluate_at, the "
        "design's own chain) in % of the well's K at τ_rec. Rows sorted by their largest change. K in {}; "
        "the values are in the table below.{}",
        K_unit(cx.u), left_out.empty() ? "" : " Wells without a panel:" + left_out);
    f.html = well_tornado_html(cx.summary, cx.u);
    return std::nullopt;
  });
}

std::string well_tornado_html(const Summary& sum, const design::OutUnits& u) {
  if (sum.well_tornado.empty()) return {};
  std::string h = fmt::format(
      "<table class=\"tornado-wells\"><tr><th>well</th><th>factor</th><th>step</th><th>low</th><th>high</th>"
      "<th>K low [{0}]</th><th>K high [{0}]</th><th>change low – high</th><th>note</th></tr>\n",
      K_unit(u));
  for (const auto& t : sum.well_tornado) {
    for (const auto& r : t.rows) {
      h += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
          "<td>{:+.1f} % – {:+.1f} %</td><td>{}</td></tr>\n",
          &r == &t.rows.front() ? esc(t.well) : "", esc(r.factor), esc(r.step), esc(r.low_text),
          esc(r.high_text), g(K_shown(u, r.K_low_m3)), g(K_shown(u, r.K_high_m3)),
          pct(r.K_low_m3, r.K_base_m3), pct(r.K_high_m3, r.K_base_m3), esc(r.note));
    }
  }
  return h + "</table>\n";
}

}  // namespace chanfrac::report::detail
