// Figs. 16 (K(τ) by σ with τ* and band) and 23 (K(τ) for several λ), and the per-well K(τ) panels.
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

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
    p.y_label = axis_label(Quantity::conductivity);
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
    for (const auto is : picks) {
      const double sigma = ax.stress_Pa[is];
      const design::Conditions c{b.mesh, b.concentration_kg_m2, b.modulus_Pa, sigma};
      const design::Result r = design::design(cx.s, c, cx.design_options);
      Series ser;
      ser.title = stress_text(sigma);
      ser.points = false;
      for (const auto& pt : r.curve) {
        const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, b.modulus_Pa, pt.tau, sigma};
        add_point(f, ser, p.title, a, pt.tau, "conductivity_um2_cm", units::um2_cm_from_m3(pt.k.K));
      }
      p.series.push_back(std::move(ser));
      const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, b.modulus_Pa, r.tau_star, sigma};
      const std::string name = stress_text(sigma);
      stars.x.push_back(r.tau_star);
      stars.y.push_back(units::um2_cm_from_m3(r.K_star_m3));
      f.rows.push_back({p.title, name, a, "tau_star", r.tau_star});
      f.rows.push_back({p.title, name, a, "K_star_um2_cm", units::um2_cm_from_m3(r.K_star_m3)});
      f.rows.push_back({p.title, name, a, "band_lo", r.band_lo});
      f.rows.push_back({p.title, name, a, "band_hi", r.band_hi});
      if (is == ibase) {
        p.bands.push_back({r.band_lo, r.band_hi, fmt::format("band at {}", stress_text(sigma))});
        p.markers.push_back({r.tau_star, fmt::format("τ* = {} at {}", g(r.tau_star), stress_text(sigma))});
        band_text =
            fmt::format("At {} the shaded band [{}, {}] is where K ≥ {} K(τ*), τ* = {} (dashed line){}{}.",
                        stress_text(sigma), g(r.band_lo), g(r.band_hi), g(cx.o.band_fraction), g(r.tau_star),
                        r.band_lo_at_table_edge ? "; the lower edge is the table's τ edge" : "",
                        r.band_hi_at_table_edge ? "; the upper edge is the table's τ edge" : "");
      }
    }
    p.series.push_back(std::move(stars));
    f.plot.panels.push_back(std::move(p));
    f.plot.columns = 1;
    f.plot.panel_width_px = 820;
    f.plot.panel_height_px = 520;
    f.caption = fmt::format(
        "K(τ) from the surrogate's φ and w_f through Eqs. 5–12, τ* = argmax K by design::design "
        "(NLopt); {}, {}, {}. {} K in µm²·cm.{}",
        mesh_text(b), conc_text(b.concentration_kg_m2), mod_text(b.modulus_Pa), band_text,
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
      p.title = fmt::format("{} (λ {}–{})", mod_text(E), g(lam_lo), g(lam_hi));
      p.x_label = "Time ratio τ = t_p/t_f [-]";
      p.y_label = axis_label(Quantity::conductivity);
      for (const double lam : lams) {
        Series ser;
        ser.title = lam == design::lambda_screen ? "λ = 275 (screen)" : fmt::format("λ = {}", g(lam));
        ser.points = false;
        ser.dashed = lam == design::lambda_screen;
        for (const double t : taus) {
          const double sigma = std::clamp(E / lam, ax.stress_Pa.front(), ax.stress_Pa.back());
          const At a{b.mesh, b.d_ave_m, b.concentration_kg_m2, E, t, sigma};
          add_point(f, ser, p.title, a, t, "conductivity_um2_cm", evaluate(cx.s, a, Quantity::conductivity));
        }
        p.series.push_back(std::move(ser));
      }
      f.plot.panels.push_back(std::move(p));
      screen +=
          fmt::format(" {}: {}.", mod_text(E),
                      has_screen ? "λ = 275 drawn dashed" : "λ = 275 lies outside this panel's λ range");
    }
    f.caption = fmt::format(
        "σ = E/λ for each curve; {}, {}. The λ = 275 line is Schlumberger's (2012) screen below which "
        "channel fracturing is deemed unsuitable (paper §5.2).{} K in µm²·cm.{}",
        mesh_text(b), conc_text(b.concentration_kg_m2), screen,
        notes_text(cx, {Axis::mesh, Axis::concentration}));
    return std::nullopt;
  });
}

// ---------------------------------------------------------------------------------------------------
// Per-well K(τ) panels.

void figure_wells(Context& cx, std::span<const wells::Well> wells) {
  if (wells.empty()) return;
  const std::string title = "Wells: conductivity vs τ per well with band and pumped τ";
  build(cx, "wells_conductivity_vs_tau", title, [&](FigureData& f) -> std::optional<std::string> {
    if (cx.ax.tau.size() < 2) return needs("τ", cx.ax.tau.size());
    std::string details;
    for (const auto& w : wells) {
      design::Result r;
      try {
        r = design::design_well(cx.s, w, cx.design_options);
      } catch (const surrogate::OutOfTable& e) {
        cx.summary.notes.push_back(fmt::format("Well {} left out of the wells figure: {}", w.id, e.what()));
        continue;
      } catch (const std::invalid_argument& e) {
        cx.summary.notes.push_back(fmt::format("Well {} left out of the wells figure: {}", w.id, e.what()));
        continue;
      }
      const auto& c = r.conditions;
      Panel p;
      p.title = fmt::format("{} ({}, {}, {}, {})", w.id, c.mesh, stress_text(c.stress_Pa),
                            mod_text(c.modulus_Pa), conc_text(c.concentration_kg_m2));
      p.x_label = "Time ratio τ = t_p/t_f [-]";
      p.y_label = axis_label(Quantity::conductivity);
      const double d_ave = cx.s.d_ave_m(
          surrogate::Query{c.mesh, c.concentration_kg_m2, c.modulus_Pa, std::nullopt, 1.0, c.stress_Pa});
      Series ser;
      ser.title = "K(τ)";
      ser.points = false;
      for (const auto& pt : r.curve) {
        const At a{c.mesh, d_ave, c.concentration_kg_m2, c.modulus_Pa, pt.tau, c.stress_Pa};
        add_point(f, ser, p.title, a, pt.tau, "conductivity_um2_cm", units::um2_cm_from_m3(pt.k.K));
      }
      p.series.push_back(std::move(ser));
      p.bands.push_back({r.band_lo, r.band_hi, fmt::format("K ≥ {} K*", g(cx.o.band_fraction))});
      p.markers.push_back({r.tau_star, fmt::format("τ* = {}", g(r.tau_star))});
      const At a{c.mesh, d_ave, c.concentration_kg_m2, c.modulus_Pa, r.tau_star, c.stress_Pa};
      f.rows.push_back({p.title, w.id, a, "tau_star", r.tau_star});
      f.rows.push_back({p.title, w.id, a, "K_star_um2_cm", units::um2_cm_from_m3(r.K_star_m3)});
      f.rows.push_back({p.title, w.id, a, "band_lo", r.band_lo});
      f.rows.push_back({p.title, w.id, a, "band_hi", r.band_hi});
      details += fmt::format(" {}: τ* = {}, band [{}, {}]", w.id, g(r.tau_star), g(r.band_lo), g(r.band_hi));
      if (r.tau_pumped) {
        p.markers.push_back({*r.tau_pumped, fmt::format("pumped τ = {}", g(*r.tau_pumped))});
        f.rows.push_back({p.title, w.id, a, "tau_pumped", *r.tau_pumped});
        details += fmt::format(", pumped τ = {} ({} the band)", g(*r.tau_pumped),
                               r.pumped_in_band.value_or(false) ? "inside" : "outside");
      }
      details += ".";
      if (!w.concentration_kg_m2) details += fmt::format(" ({}: no concentration given, 8 kg/m² used)", w.id);
      f.plot.panels.push_back(std::move(p));
    }
    if (f.plot.panels.empty()) return std::string("no well lies inside the table (see the notes)");
    f.caption = fmt::format(
        "Each panel: K(τ) at the well's closure stress, rock modulus, mesh and concentration from the "
        "surrogate and Eqs. 5–12; shaded: the τ band where K ≥ {} K(τ*) (design::design_well); dashed lines: "
        "τ* and the pumped τ = t_p/t_f where the well file gives them. K in µm²·cm.{}",
        g(cx.o.band_fraction), details);
    return std::nullopt;
  });
}

}  // namespace chanfrac::report::detail
