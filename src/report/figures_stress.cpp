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

std::optional<std::string> vs_stress(Context& cx, FigureData& f, const std::vector<Group>& groups,
                                     const std::vector<Quantity>& quantities) {
  const auto& sig = cx.ax.stress_Pa;
  for (const Quantity q : quantities) {
    Panel p;
    p.title = fmt::format("{} vs closure stress", short_name(q));
    p.x_label = "Closure stress σ [MPa]";
    p.y_label = axis_label(q);
    for (const auto& gr : groups) {
      Series ser;
      ser.title = gr.title;
      for (const double sigma : sig) {
        At a = gr.at;
        a.sigma = sigma;
        add_point(f, ser, p.title, a, MPa(sigma), csv_name(q), evaluate(cx.s, a, q));
      }
      p.series.push_back(std::move(ser));
    }
    f.plot.panels.push_back(std::move(p));
  }
  return std::nullopt;
}

}  // namespace

void figures_vs_stress(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const At base = base_at(b);
  const std::string fixed_tau = fmt::format("{}, {} (10 mm pillar)", mod_text(b.modulus_Pa), tau_text(b.tau));

  // By mesh (Figs. 10, 11).
  std::vector<Group> by_mesh;
  for (const auto& m : ax.mesh) {
    At a = base;
    a.mesh = m.label;
    a.d_ave_m = m.d_ave_m;
    const double sieve = design::analytic_d_ave_m(cx.s, m.label);
    by_mesh.push_back({fmt::format("{} (d_ave {} mm)", m.label, g(units::mm_from_m(sieve))), a});
  }
  const std::string mesh_cond = fmt::format("{}, {}.", conc_text(b.concentration_kg_m2), fixed_tau);
  for (const bool conductivity : {false, true}) {
    const std::string id = conductivity ? "fig11_conductivity_by_mesh" : "fig10_porosity_aperture_by_mesh";
    const std::string title = conductivity
                                  ? "Fig. 11: fracture conductivity vs closure stress by proppant mesh"
                                  : "Fig. 10: pillar porosity and channel aperture vs closure stress by mesh";
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.mesh.size() < 2) return needs("mesh", ax.mesh.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      f.caption = fmt::format("One curve per proppant mesh; {}{}", mesh_cond,
                              notes_text(cx, {Axis::concentration, Axis::modulus, Axis::tau}));
      f.caption +=
          conductivity
              ? " K = k_0 w_f (Eqs. 6–12) in µm²·cm; stress in MPa."
              : " Porosity [-] and channel aperture w_f (midway between pillars) in mm; stress in MPa.";
      return vs_stress(cx, f, by_mesh,
                       conductivity ? std::vector{Quantity::conductivity}
                                    : std::vector{Quantity::porosity, Quantity::aperture});
    });
  }

  // By concentration (Figs. 12, 13).
  std::vector<Group> by_conc;
  for (const auto ic : spread(ax.concentration_kg_m2.size(), max_series)) {
    At a = base;
    a.c = ax.concentration_kg_m2[ic];
    by_conc.push_back({conc_text(a.c), a});
  }
  const std::string conc_cond = fmt::format("{}, {}.", mesh_text(b), fixed_tau);
  for (const bool conductivity : {false, true}) {
    const std::string id =
        conductivity ? "fig13_conductivity_by_concentration" : "fig12_porosity_aperture_by_concentration";
    const std::string title =
        conductivity ? "Fig. 13: fracture conductivity vs closure stress by proppant concentration"
                     : "Fig. 12: pillar porosity and channel aperture vs closure stress by concentration";
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.concentration_kg_m2.size() < 2) return needs("concentration", ax.concentration_kg_m2.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      f.caption =
          fmt::format("One curve per areal proppant concentration (kg/m² over the pillar footprint); {}{}",
                      conc_cond, notes_text(cx, {Axis::mesh, Axis::modulus, Axis::tau}));
      f.caption += conductivity ? " K in µm²·cm; stress in MPa." : " Aperture in mm; stress in MPa.";
      return vs_stress(cx, f, by_conc,
                       conductivity ? std::vector{Quantity::conductivity}
                                    : std::vector{Quantity::porosity, Quantity::aperture});
    });
  }

  // By τ (Figs. 14, 15).
  std::vector<Group> by_tau;
  for (const auto it : spread(ax.tau.size(), max_series)) {
    At a = base;
    a.tau = ax.tau[it];
    by_tau.push_back({tau_text(a.tau), a});
  }
  const std::string tau_cond =
      fmt::format("{}, {}, {}.", mesh_text(b), conc_text(b.concentration_kg_m2), mod_text(b.modulus_Pa));
  for (const bool aperture : {false, true}) {
    const std::string id = aperture ? "fig15_aperture_by_tau" : "fig14_porosity_failures_by_tau";
    const std::string title = aperture ? "Fig. 15: channel aperture vs closure stress by time ratio τ"
                                       : "Fig. 14: pillar porosity and cumulative bond failures vs closure "
                                         "stress by time ratio τ";
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.tau.size() < 2) return needs("τ", ax.tau.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      f.caption = fmt::format("One curve per table τ (pillar radius 5 mm, cell side from Eq. 5); {}{}",
                              tau_cond, notes_text(cx, {Axis::mesh, Axis::concentration, Axis::modulus}));
      f.caption +=
          aperture ? " Aperture in mm; stress in MPa."
                   : " Bond failures are tensile + shear parallel-bond breaks in the pillar; stress in MPa.";
      return vs_stress(
          cx, f, by_tau,
          aperture ? std::vector{Quantity::aperture} : std::vector{Quantity::porosity, Quantity::failures});
    });
  }
}

// ---------------------------------------------------------------------------------------------------
// Figs. 17–20: aperture and conductivity vs λ = E/σ, by rock modulus (σ varies) and by stress (E varies).

void figures_lambda(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const std::string cond = fmt::format("{}, {}, {} (table value nearest the paper's 0.75).", mesh_text(b),
                                       conc_text(b.concentration_kg_m2), tau_text(b.tau));
  for (const Quantity q : {Quantity::aperture, Quantity::conductivity}) {
    const bool ap = q == Quantity::aperture;
    const std::string id =
        ap ? "fig17_aperture_vs_lambda_by_modulus" : "fig18_conductivity_vs_lambda_by_modulus";
    const std::string title = fmt::format("Fig. {}: {} vs λ = E/σ by rock modulus", ap ? 17 : 18,
                                          ap ? "channel aperture" : "fracture conductivity");
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.modulus_Pa.size() < 2) return needs("rock modulus", ax.modulus_Pa.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      Panel p;
      p.title = fmt::format("{} vs λ by E", short_name(q));
      p.x_label = "λ = E/σ [-]";
      p.y_label = axis_label(q);
      for (const auto ie : spread(ax.modulus_Pa.size(), max_series)) {
        Series ser;
        ser.title = mod_text(ax.modulus_Pa[ie]);
        for (std::size_t k = ax.stress_Pa.size(); k-- > 0;) {  // increasing λ
          At a = base_at(b);
          a.E = ax.modulus_Pa[ie];
          a.sigma = ax.stress_Pa[k];
          add_point(f, ser, p.title, a, a.E / a.sigma, csv_name(q), evaluate(cx.s, a, q));
        }
        p.series.push_back(std::move(ser));
      }
      f.plot.panels.push_back(std::move(p));
      f.plot.columns = 1;
      f.caption = fmt::format(
          "Each curve keeps E fixed and runs over the table's closure stresses "
          "({}–{} MPa), so λ = E/σ rises as σ falls (the paper quotes σ = 41.4 MPa for this figure, which "
          "cannot vary λ at fixed E). {} {}{}",
          g(MPa(ax.stress_Pa.front())), g(MPa(ax.stress_Pa.back())), cond,
          ap ? "Aperture in mm." : "K in µm²·cm.",
          notes_text(cx, {Axis::mesh, Axis::concentration, Axis::tau}));
      return std::nullopt;
    });
  }
  for (const Quantity q : {Quantity::aperture, Quantity::conductivity}) {
    const bool ap = q == Quantity::aperture;
    const std::string id =
        ap ? "fig19_aperture_vs_lambda_by_stress" : "fig20_conductivity_vs_lambda_by_stress";
    const std::string title = fmt::format("Fig. {}: {} vs λ = E/σ by closure stress", ap ? 19 : 20,
                                          ap ? "channel aperture" : "fracture conductivity");
    build(cx, id, title, [&](FigureData& f) -> std::optional<std::string> {
      if (ax.modulus_Pa.size() < 2) return needs("rock modulus", ax.modulus_Pa.size());
      if (ax.stress_Pa.size() < 2) return needs("closure stress", ax.stress_Pa.size());
      Panel p;
      p.title = fmt::format("{} vs λ by σ", short_name(q));
      p.x_label = "λ = E/σ [-]";
      p.y_label = axis_label(q);
      for (const auto is : spread(ax.stress_Pa.size(), 5)) {
        Series ser;
        ser.title = stress_text(ax.stress_Pa[is]);
        for (const double E : ax.modulus_Pa) {
          At a = base_at(b);
          a.E = E;
          a.sigma = ax.stress_Pa[is];
          add_point(f, ser, p.title, a, a.E / a.sigma, csv_name(q), evaluate(cx.s, a, q));
        }
        p.series.push_back(std::move(ser));
      }
      f.plot.panels.push_back(std::move(p));
      f.plot.columns = 1;
      f.caption =
          fmt::format("Each curve keeps σ fixed and runs over the table's rock moduli ({}–{} GPa). {} {}{}",
                      g(GPa(ax.modulus_Pa.front())), g(GPa(ax.modulus_Pa.back())), cond,
                      ap ? "Aperture in mm." : "K in µm²·cm.",
                      notes_text(cx, {Axis::mesh, Axis::concentration, Axis::tau}));
      return std::nullopt;
    });
  }
}

}  // namespace chanfrac::report::detail
