// Figs. 10–15 (quantities vs closure stress) and 17–20 (vs λ = E/σ) of the report.
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "model/units.hpp"
#include "report/figure.hpp"

namespace chanfrac::report::detail {

// ---------------------------------------------------------------------------------------------------
// Figs. 10–15: quantities vs closure stress, one curve per value of a grouping axis.

namespace {

struct Group {
  std::string title;
  At at;  ///< σ is replaced by each stress node
};

/// Error bars: ± one standard deviation over the packing seeds at the table's nodes.
constexpr const char* seed_bars_text =
    " Error bars: ± one standard deviation over the table's packing seeds at each node (K: at φ ± s_φ and "
    "w_f ± s_w together).";

std::optional<std::string> vs_stress(Context& cx, FigureData& f, const std::vector<Group>& groups,
                                     const std::vector<Quantity>& quantities) {
  const auto& sig = cx.ax.stress_Pa;
  bool bars = false;
  std::string log;
  for (const Quantity q : quantities) {
    Panel p;
    p.title = fmt::format("{} vs closure stress", short_name(q));
    p.x_label = fmt::format("Closure stress σ [{}]", stress_unit(cx.u));
    p.y_label = axis_label(q, cx.u);
    for (const auto& gr : groups) {
      Series ser;
      ser.title = gr.title;
      for (const double sigma : sig) {
        At a = gr.at;
        a.sigma = sigma;
        bars = add_quantity(cx, f, ser, p.title, a, cx.u.stress(sigma), q) || bars;
      }
      p.series.push_back(std::move(ser));
    }
    if (q == Quantity::conductivity) log = log_K_axis(p);
    f.plot.panels.push_back(std::move(p));
  }
  f.caption += log;
  if (bars) f.caption += seed_bars_text;
  return std::nullopt;
}

}  // namespace

namespace {

/// One figure of quantities against closure stress: its grouping axis (≥ 2 values needed), curves and
/// caption parts.
struct StressFigure {
  std::string id, title;
  const char* axis;       ///< the grouping axis, for the skip reason
  std::size_t axis_size;  ///< its number of table values
  std::string read;       ///< "Read: …", what to take from the figure
  std::string curves;     ///< what one curve is and the conditions held
  std::string units;      ///< the quantities' and stress units
  const std::vector<Group>* groups;
  std::vector<Quantity> quantities;
};

void stress_figure(Context& cx, const StressFigure& sf) {
  build(cx, sf.id, sf.title, [&](FigureData& f) -> std::optional<std::string> {
    if (sf.axis_size < 2) return needs(sf.axis, sf.axis_size);
    if (cx.ax.stress_Pa.size() < 2) return needs("closure stress", cx.ax.stress_Pa.size());
    f.caption = sf.read + " " + sf.curves + sf.units;
    return vs_stress(cx, f, *sf.groups, sf.quantities);
  });
}

}  // namespace

void figures_vs_stress(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const At base = base_at(b);
  const design::OutUnits& u = cx.u;
  const std::string fixed_tau =
      fmt::format("{}, {} ({} pillar)", mod_text(u, b.modulus_Pa), tau_text(b.tau), u.small_text(10e-3, 2));
  const std::string stress_in = fmt::format("stress in {}.", stress_unit(u));
  const std::string K_in = fmt::format(" K in {}; ", K_unit(u));
  const std::string aperture_in = fmt::format(" Aperture in {}; ", small_unit(u));

  std::vector<Group> by_mesh, by_conc, by_tau;
  for (const auto& m : ax.mesh) {
    At a = base;
    a.mesh = m.label;
    a.d_ave_m = m.d_ave_m;
    const double sieve = design::analytic_d_ave_m(cx.s, m.label);
    by_mesh.push_back({fmt::format("{} (d_ave {})", m.label, u.small_text(sieve)), a});
  }
  for (const auto ic : spread(ax.concentration_kg_m2.size(), max_series)) {
    At a = base;
    a.c = ax.concentration_kg_m2[ic];
    by_conc.push_back({conc_text(u, a.c), a});
  }
  for (const auto it : spread(ax.tau.size(), max_series)) {
    At a = base;
    a.tau = ax.tau[it];
    by_tau.push_back({tau_text(a.tau), a});
  }
  const std::string mesh_curves =
      fmt::format("One curve per proppant mesh; {}, {}.{}", conc_text(u, b.concentration_kg_m2), fixed_tau,
                  notes_text(cx, {Axis::concentration, Axis::modulus, Axis::tau}));
  const std::string conc_curves =
      fmt::format("One curve per areal proppant concentration (over the pillar footprint); {}, {}.{}",
                  mesh_text(b), fixed_tau, notes_text(cx, {Axis::mesh, Axis::modulus, Axis::tau}));
  const std::string tau_curves = fmt::format(
      "One curve per table τ (pillar radius {}, cell side from Eq. 5); {}, {}, {}.{}", u.small_text(5e-3, 2),
      mesh_text(b), conc_text(u, b.concentration_kg_m2), mod_text(u, b.modulus_Pa),
      notes_text(cx, {Axis::mesh, Axis::concentration, Axis::modulus}));
  using Q = Quantity;
  const std::vector<StressFigure> figures{
      {"fig10_porosity_aperture_by_mesh",
       "Fig. 10: pillar porosity and channel aperture vs closure stress by mesh",
       "mesh",
       ax.mesh.size(),
       "Read: porosity and channel opening of each mesh as the fracture closes.",
       mesh_curves,
       fmt::format(" Porosity [-] and channel aperture w_f (midway between pillars) in {}; ", small_unit(u)) +
           stress_in,
       &by_mesh,
       {Q::porosity, Q::aperture}},
      {"fig11_conductivity_by_mesh",
       "Fig. 11: fracture conductivity vs closure stress by proppant mesh",
       "mesh",
       ax.mesh.size(),
       "Read: how much more conductivity the coarser mesh keeps at each closure stress (the paper: K rises "
       "with mesh size).",
       mesh_curves,
       fmt::format(" K = k_0 w_f (Eqs. 6–12) in {}; ", K_unit(u)) + stress_in,
       &by_mesh,
       {Q::conductivity}},
      {"fig12_porosity_aperture_by_concentration",
       "Fig. 12: pillar porosity and channel aperture vs closure stress by concentration",
       "concentration",
       ax.concentration_kg_m2.size(),
       "Read: the denser initial pack of a higher concentration and how the aperture gap between "
       "concentrations closes with stress.",
       conc_curves,
       aperture_in + stress_in,
       &by_conc,
       {Q::porosity, Q::aperture}},
      {"fig13_conductivity_by_concentration",
       "Fig. 13: fracture conductivity vs closure stress by proppant concentration",
       "concentration",
       ax.concentration_kg_m2.size(),
       "Read: the conductivity gained per unit of concentration and the fast drop at low stress (the paper: "
       "52–54 % from 5 to 10 MPa; see the comparison section).",
       conc_curves,
       K_in + stress_in,
       &by_conc,
       {Q::conductivity}},
      {"fig14_porosity_failures_by_tau",
       "Fig. 14: pillar porosity and cumulative bond failures vs closure stress by time ratio τ",
       "τ",
       ax.tau.size(),
       "Read: whether porosity turns up at high stress (pillar breakdown in the paper) and how bond failures "
       "fall as τ grows.",
       tau_curves,
       " Bond failures are tensile + shear parallel-bond breaks in the pillar; " + stress_in,
       &by_tau,
       {Q::porosity, Q::failures}},
      {"fig15_aperture_by_tau",
       "Fig. 15: channel aperture vs closure stress by time ratio τ",
       "τ",
       ax.tau.size(),
       "Read: a larger τ (wider pillars) keeps more of the fracture open.",
       tau_curves,
       aperture_in + stress_in,
       &by_tau,
       {Q::aperture}},
  };
  for (const auto& sf : figures) stress_figure(cx, sf);
}

// ---------------------------------------------------------------------------------------------------
// Figs. 17–20: aperture and conductivity vs λ = E/σ, by rock modulus (σ varies) and by stress (E varies).

namespace {

/// One λ figure: curves of fixed E over the table's stresses (Figs. 17, 18; by_modulus) or of fixed σ over
/// its moduli (Figs. 19, 20), of the aperture or K.
void lambda_figure(Context& cx, Quantity q, bool by_modulus) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const bool ap = q == Quantity::aperture;
  const int number = (by_modulus ? 17 : 19) + (ap ? 0 : 1);
  const char* what = ap ? "aperture" : "conductivity";
  const std::string id =
      fmt::format("fig{}_{}_vs_lambda_by_{}", number, what, by_modulus ? "modulus" : "stress");
  const std::string title =
      fmt::format("Fig. {}: {} vs λ = E/σ by {}", number, ap ? "channel aperture" : "fracture conductivity",
                  by_modulus ? "rock modulus" : "closure stress");
  build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
    if (ax.modulus_Pa.size() < 2) return needs("rock modulus", ax.modulus_Pa.size());
    if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
    Panel p;
    p.title = fmt::format("{} vs λ by {}", short_name(q), by_modulus ? "E" : "σ");
    p.x_label = "λ = E/σ [-]";
    p.y_label = axis_label(q, cx.u);
    bool bars = false;
    const auto& curves = by_modulus ? ax.modulus_Pa : ax.stress_Pa;
    for (const auto ic : spread(curves.size(), by_modulus ? max_series : 5)) {
      Series ser;
      ser.title = by_modulus ? mod_text(cx.u, curves[ic]) : stress_text(cx.u, curves[ic]);
      // By E: σ from the largest down (increasing λ); by σ: E upwards.
      const auto& along = by_modulus ? ax.stress_Pa : ax.modulus_Pa;
      for (std::size_t k = 0; k < along.size(); ++k) {
        At a = base_at(b);
        a.E = by_modulus ? curves[ic] : along[k];
        a.sigma = by_modulus ? along[along.size() - 1 - k] : curves[ic];
        bars = add_quantity(cx, f, ser, p.title, a, a.E / a.sigma, q) || bars;
      }
      p.series.push_back(std::move(ser));
    }
    const std::string log = ap ? "" : log_K_axis(p);
    f.plot.panels.push_back(std::move(p));
    f.plot.columns = 1;
    const std::string read =
        by_modulus
            ? fmt::format(
                  "Read: whether curves of different E collapse onto one λ curve (then λ alone "
                  "predicts the channel). Each curve keeps E fixed and runs over the table's closure "
                  "stresses ({}–{} {}), so λ = E/σ rises as σ falls (the paper quotes σ = 41.4 MPa "
                  "for this figure, which cannot vary λ at fixed E).",
                  g(cx.u.stress(ax.stress_Pa.front())), g(cx.u.stress(ax.stress_Pa.back())),
                  stress_unit(cx.u))
            : fmt::format(
                  "Read: how much a stiffer rock (larger E at the same σ) helps the channel. Each curve "
                  "keeps σ fixed and runs over the table's rock moduli ({}–{} {}).",
                  g(cx.u.modulus(ax.modulus_Pa.front())), g(cx.u.modulus(ax.modulus_Pa.back())),
                  cx.u.field ? "Mpsi" : "GPa");
    f.caption =
        fmt::format("{} {}, {}, {} (table value nearest the paper's 0.75). {} in {}.{}{}{}", read,
                    mesh_text(b), conc_text(cx.u, b.concentration_kg_m2), tau_text(b.tau),
                    ap ? "Aperture" : "K", ap ? small_unit(cx.u) : K_unit(cx.u), log,
                    bars ? seed_bars_text : "", notes_text(cx, {Axis::mesh, Axis::concentration, Axis::tau}));
    return std::nullopt;
  });
}

}  // namespace

void figures_lambda(Context& cx) {
  for (const bool by_modulus : {true, false}) {
    for (const Quantity q : {Quantity::aperture, Quantity::conductivity}) lambda_figure(cx, q, by_modulus);
  }
}

}  // namespace chanfrac::report::detail
