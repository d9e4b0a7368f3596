// Figs. 16 (K(τ) by σ with τ* and band) and 23 (K(τ) for several λ), and the per-well K(τ) panels.
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "design/uncertainty.hpp"
#include "model/units.hpp"
#include "report/figure.hpp"

namespace chanfrac::report::detail {

// ---------------------------------------------------------------------------------------------------
// Fig. 16: K(τ) by closure stress with τ* and the band (design::design).

void figure_16(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const std::string title = "Fig. 16: fracture conductivity vs time ratio τ by closure stress";
  build(cx, "fig16_conductivity_vs_tau_by_stress", title, [&](FigureData& f) -> std::optional<std::string> {
    if (ax.tau.size() < 2) return needs("τ", ax.tau.size());
    Panel p;
    p.title = "Conductivity vs τ";
    p.x_label = "Time ratio τ = t_p/t_f [-]";
    p.y_label = axis_label(Quantity::conductivity, cx.u);
    Series stars;
    stars.title = "τ* (each σ)";
    stars.line = false;
    std::vector<std::size_t> picks = spread(ax.stress_Pa.size(), 5);
    const std::size_t ibase = nearest(ax.stress_Pa, b.stress_Pa).index;
    if (std::find(picks.begin(), picks.end(), ibase) == picks.end()) {
      picks.push_back(ibase);
      std::sort(picks.begin(), picks.end());
    }
    std::string band_text;
    std::optional<Series> node_series;
    for (const auto is : picks) {
      const double sigma = ax.stress_Pa[is];
      const design::Conditions c{b.mesh, b.concentration_kg_m2, b.modulus_Pa, sigma};
      const design::Result r = design::design(cx.s, c, cx.design_options);
      Series ser;
      ser.title = stress_text(cx.u, sigma);
      ser.points = false;
      for (const auto& pt : r.curve) {
        const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, b.modulus_Pa, pt.tau, sigma};
        add_point(f, ser, p.title, a, pt.tau, csv_name(Quantity::conductivity, cx.u), K_shown(cx.u, pt.k.K));
      }
      p.series.push_back(std::move(ser));
      const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, b.modulus_Pa, r.tau_star, sigma};
      const std::string name = stress_text(cx.u, sigma);
      stars.x.push_back(r.tau_star);
      stars.y.push_back(K_shown(cx.u, r.K_star_m3));
      f.rows.push_back({p.title, name, a, "tau_star", r.tau_star});
      f.rows.push_back({p.title, name, a, "K_star_" + K_key(cx.u), K_shown(cx.u, r.K_star_m3)});
      f.rows.push_back({p.title, name, a, "band_lo", r.band_lo});
      f.rows.push_back({p.title, name, a, "band_hi", r.band_hi});
      if (is == ibase) {
        p.bands.push_back({r.band_lo, r.band_hi, fmt::format("band at {}", stress_text(cx.u, sigma))});
        p.markers.push_back(
            {r.tau_star, fmt::format("τ* = {} at {}", g(r.tau_star), stress_text(cx.u, sigma))});
        Series nodes;  // the table's τ nodes at this σ with their seed spread
        nodes.title = fmt::format("table nodes at {} (± seed SD)", stress_text(cx.u, sigma));
        nodes.line = false;
        for (const double t : ax.tau) {
          const At at{b.mesh, b.mesh_coordinate_m, b.concentration_kg_m2, b.modulus_Pa, t, sigma};
          add_quantity(cx, f, nodes, p.title, at, t, Quantity::conductivity);
        }
        node_series = std::move(nodes);
        band_text = fmt::format(
            "At {} the shaded band [{}, {}] is where K ≥ {} K(τ*), τ* = {} (dashed line){}{}.",
            stress_text(cx.u, sigma), g(r.band_lo), g(r.band_hi), g(cx.o.band_fraction), g(r.tau_star),
            r.band_lo_at_table_edge ? "; the lower edge is the table's τ edge" : "",
            r.band_hi_at_table_edge ? "; the upper edge is the table's τ edge" : "");
      }
    }
    p.series.push_back(std::move(stars));
    const bool bars = node_series && node_series->has_y_errors();
    if (node_series) p.series.push_back(std::move(*node_series));
    const std::string log = log_K_axis(p);
    f.plot.panels.push_back(std::move(p));
    f.plot.columns = 1;
    f.plot.panel_width_px = 820;
    f.plot.panel_height_px = 520;
    f.caption = fmt::format(
        "Read: where the optimum τ* lies at each closure stress and how wide the τ band is; a flat top means "
        "τ matters little there. K(τ) from the surrogate's φ and w_f through Eqs. 5–12, τ* = argmax K by "
        "design::design (NLopt); {}, {}, {}. {} K in {}.{}{}{}",
        mesh_text(b), conc_text(cx.u, b.concentration_kg_m2), mod_text(cx.u, b.modulus_Pa), band_text,
        K_unit(cx.u), log,
        bars ? " Symbols with error bars: the table's nodes at the band's σ, ± one standard deviation over "
               "the "
               "packing seeds."
             : "",
        notes_text(cx, {Axis::mesh, Axis::concentration, Axis::modulus, Axis::stress}));
    return std::nullopt;
  });
}

// ---------------------------------------------------------------------------------------------------
// Fig. 23: K(τ) for several λ, one panel per rock modulus.

namespace {

std::vector<double> tau_grid(const surrogate::Axes& ax) {
  std::vector<double> t;
  const double lo = ax.tau.front(), hi = ax.tau.back();
  for (std::size_t i = 0; i < tau_curve_points; ++i) {
    t.push_back(lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(tau_curve_points - 1));
  }
  t.back() = hi;
  return t;
}

}  // namespace

void figure_23(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const std::string title = "Fig. 23: fracture conductivity vs τ for several λ, one panel per rock modulus";
  build(cx, "fig23_conductivity_vs_tau_by_lambda", title, [&](FigureData& f) -> std::optional<std::string> {
    if (ax.tau.size() < 2) return needs("τ", ax.tau.size());
    if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
    const std::vector<double> candidates{50, 100, 150, 200, 275, 400, 600, 800, 1000, 1500, 2000, 3000, 5000};
    const auto taus = tau_grid(ax);
    std::string screen;
    bool log_panels = false;
    for (const auto ie : spread(ax.modulus_Pa.size(), 4)) {
      const double E = ax.modulus_Pa[ie];
      const double lam_lo = E / ax.stress_Pa.back(), lam_hi = E / ax.stress_Pa.front();
      std::vector<double> in;
      for (const double l : candidates)
        if (l >= lam_lo && l <= lam_hi) in.push_back(l);
      std::vector<double> lams;
      for (const auto k : spread(in.size(), max_series)) lams.push_back(in[k]);
      const bool has_screen = std::find(in.begin(), in.end(), design::lambda_screen) != in.end();
      if (has_screen && std::find(lams.begin(), lams.end(), design::lambda_screen) == lams.end()) {
        lams.push_back(design::lambda_screen);
        std::sort(lams.begin(), lams.end());
      }
      if (lams.empty()) lams = {lam_lo, lam_hi};  // no round λ in range: use the range's ends
      Panel p;
      p.title = fmt::format("{} (λ {}–{})", mod_text(cx.u, E), g(lam_lo), g(lam_hi));
      p.x_label = "Time ratio τ = t_p/t_f [-]";
      p.y_label = axis_label(Quantity::conductivity, cx.u);
      for (const double lam : lams) {
        Series ser;
        ser.title = lam == design::lambda_screen ? "λ = 275 (screen)" : fmt::format("λ = {}", g(lam));
        ser.points = false;
        ser.dashed = lam == design::lambda_screen;
        for (const double t : taus) {
          const double sigma = std::clamp(E / lam, ax.stress_Pa.front(), ax.stress_Pa.back());
          const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, E, t, sigma};
          add_point(f, ser, p.title, a, t, csv_name(Quantity::conductivity, cx.u),
                    evaluate(cx.s, a, Quantity::conductivity, cx.u));
        }
        p.series.push_back(std::move(ser));
      }
      if (!log_K_axis(p).empty()) log_panels = true;
      f.plot.panels.push_back(std::move(p));
      screen +=
          fmt::format(" {}: {}.", mod_text(cx.u, E),
                      has_screen ? "λ = 275 drawn dashed" : "λ = 275 lies outside this panel's λ range");
    }
    f.caption = fmt::format(
        "Read: how much conductivity a well with a given λ = E/σ can reach and where its optimum τ "
        "lies. σ = E/λ for each curve; {}, {}. The λ = 275 line is Schlumberger's (2012) screen below which "
        "channel fracturing is deemed unsuitable (paper §5.2).{} K in {}.{}{}",
        mesh_text(b), conc_text(cx.u, b.concentration_kg_m2), screen, K_unit(cx.u),
        log_panels ? " K axes logarithmic where a panel's K spans two decades or more." : "",
        notes_text(cx, {Axis::mesh, Axis::concentration}));
    return std::nullopt;
  });
}

// ---------------------------------------------------------------------------------------------------
// Per-well K(τ) panels, from the designs of Summary::wells (design_wells in wells_summary.cpp).

namespace {

/// The panel of one designed well: K(τ), band, τ*, τ_rec and pumped τ; τ* and the band edges with their
/// bootstrap intervals as error bars when the design has them.
Panel well_panel(Context& cx, FigureData& f, const WellRow& w, const design::Result& r) {
  const auto& c = r.conditions;
  Panel p;
  p.title = fmt::format("{} ({}, {}, {}, {})", w.id, c.mesh, stress_text(cx.u, c.stress_Pa),
                        mod_text(cx.u, c.modulus_Pa), conc_text(cx.u, c.concentration_kg_m2));
  p.x_label = "Time ratio τ = t_p/t_f [-]";
  p.y_label = axis_label(Quantity::conductivity, cx.u);
  const double d_ave = cx.s.d_ave_m(
      surrogate::Query{c.mesh, c.concentration_kg_m2, c.modulus_Pa, std::nullopt, 1.0, c.stress_Pa});
  const std::string Kq = csv_name(Quantity::conductivity, cx.u);
  Series ser;
  ser.title = "K(τ)";
  ser.points = false;
  for (const auto& pt : r.curve) {
    const At a{c.mesh, d_ave, c.concentration_kg_m2, c.modulus_Pa, pt.tau, c.stress_Pa};
    add_point(f, ser, p.title, a, pt.tau, Kq, K_shown(cx.u, pt.k.K));
  }
  p.series.push_back(std::move(ser));
  p.bands.push_back({r.band_lo, r.band_hi, fmt::format("K ≥ {} K*", g(cx.o.band_fraction))});
  if (r.tau_recommended == r.tau_star) {
    p.markers.push_back({r.tau_star, fmt::format("τ* = τ_rec = {}", g(r.tau_star))});
  } else {
    p.markers.push_back({r.tau_star, fmt::format("τ* = {}", g(r.tau_star))});
    p.markers.push_back({r.tau_recommended, fmt::format("τ_rec = {}", g(r.tau_recommended))});
  }
  const At a{c.mesh, d_ave, c.concentration_kg_m2, c.modulus_Pa, r.tau_star, c.stress_Pa};
  f.rows.push_back({p.title, w.id, a, "tau_star", r.tau_star});
  f.rows.push_back({p.title, w.id, a, "K_star_" + K_key(cx.u), K_shown(cx.u, r.K_star_m3)});
  f.rows.push_back({p.title, w.id, a, "band_lo", r.band_lo});
  f.rows.push_back({p.title, w.id, a, "band_hi", r.band_hi});
  f.rows.push_back({p.title, w.id, a, "tau_recommended", r.tau_recommended});
  if (r.tau_pumped) {
    p.markers.push_back({*r.tau_pumped, fmt::format("pumped τ = {}", g(*r.tau_pumped))});
    f.rows.push_back({p.title, w.id, a, "tau_pumped", *r.tau_pumped});
  }
  if (r.uncertainty && r.uncertainty->spread_available) {
    const design::Uncertainty& un = *r.uncertainty;
    Series star;
    star.title = "τ*, K* with intervals";
    star.line = false;
    star.x = {r.tau_star};
    star.y = {K_shown(cx.u, r.K_star_m3)};
    star.x_lo = {un.tau_star.lo};
    star.x_hi = {un.tau_star.hi};
    star.y_lo = {K_shown(cx.u, un.K_star_m3.lo)};
    star.y_hi = {K_shown(cx.u, un.K_star_m3.hi)};
    p.series.push_back(std::move(star));
    Series edges;
    edges.title = "band edges with intervals";
    edges.line = false;
    const double fK = K_shown(cx.u, cx.o.band_fraction * r.K_star_m3);
    edges.x = {r.band_lo, r.band_hi};
    edges.y = {fK, fK};
    edges.x_lo = {un.band_lo.lo, un.band_hi.lo};
    edges.x_hi = {un.band_lo.hi, un.band_hi.hi};
    p.series.push_back(std::move(edges));
    for (const auto& [q, i] : {std::pair{"tau_star", un.tau_star}, std::pair{"band_lo", un.band_lo},
                               std::pair{"band_hi", un.band_hi}}) {
      f.rows.push_back({p.title, w.id, a, std::string(q) + "_interval_lo", i.lo});
      f.rows.push_back({p.title, w.id, a, std::string(q) + "_interval_hi", i.hi});
    }
  }
  return p;
}

}  // namespace

void figure_wells(Context& cx) {
  if (cx.summary.wells.empty()) return;
  const std::string title = "Wells: conductivity vs τ per well with band, τ*, τ_rec and pumped τ";
  build(cx, "wells_conductivity_vs_tau", title, [&](FigureData& f) -> std::optional<std::string> {
    if (cx.ax.tau.size() < 2) return needs("τ", cx.ax.tau.size());
    bool intervals = false;
    double coverage = 0.0;
    std::string method;  // the bootstrap that ran (design/uncertainty.hpp): per-seed or parametric
    std::string left_out;
    for (const auto& w : cx.summary.wells) {
      if (!w.result) {
        left_out += fmt::format(" {}: {}.", w.id, w.error);
        continue;
      }
      Panel p = well_panel(cx, f, w, *w.result);
      if (p.series.size() > 1) {
        intervals = true;
        coverage = w.result->uncertainty->coverage;
        method = w.result->uncertainty->method;
      }
      f.plot.panels.push_back(std::move(p));
    }
    if (f.plot.panels.empty()) return "no well has a design:" + left_out;
    f.caption = fmt::format(
        "Read: for each well, how far the pumped τ sits from the optimum τ* and whether it lies in the band; "
        "τ_rec is the design's recommendation (the summary table gives its reason). Each panel: K(τ) at the "
        "well's effective closure stress, rock modulus, mesh and concentration (design::design_well); "
        "shaded: the τ band where K ≥ {} K(τ*); dashed lines: τ*, τ_rec and the pumped τ = t_p/t_f.{} "
        "K in {}.{}{}",
        g(cx.o.band_fraction),
        intervals ? fmt::format(" Error bars: the {:.0f} % bootstrap intervals of τ*, K* and the band edges "
                                "over the table's seed spread ({}).",
                                100.0 * coverage, method)
                  : " No intervals (none requested, or the table has one seed per node).",
        K_unit(cx.u), "", left_out.empty() ? "" : " Wells without a panel:" + left_out);
    return std::nullopt;
  });
}

}  // namespace chanfrac::report::detail
