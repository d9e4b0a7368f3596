// Conductivity against closure stress at the API 2,000-psi steps (API RP 19D / ISO 13503-5 long-term
// conductivity tests load in 2,000-psi steps), the way fracture-design tools list proppant packs: one
// curve per mesh at the base case, in mD·ft against psi beside µm²·cm against MPa, with the values as a
// table under the figure. K from design::conductivity_m3 (surrogate + model) at the base τ.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "model/units.hpp"
#include "report/figure.hpp"
#include "report/html_text.hpp"

namespace chanfrac::report::detail {

namespace {

constexpr double api_step_psi = 2000.0;

/// v to three significant figures without an exponent (a data-sheet number: 2900000, not 2.9e+06).
std::string three_figures(double v) {
  if (!(v > 0.0)) return fmt::format("{:g}", v);
  const int digits = static_cast<int>(std::floor(std::log10(v))) + 1;
  if (digits >= 3) {
    const double step = std::pow(10.0, digits - 3);
    return fmt::format("{:.0f}", std::round(v / step) * step);
  }
  return fmt::format("{:.{}f}", v, 3 - digits);
}

/// The 2,000-psi multiples inside the table's stress range [Pa].
std::vector<double> api_steps_Pa(const surrogate::Axes& ax) {
  std::vector<double> out;
  for (double psi = api_step_psi;; psi += api_step_psi) {
    const double Pa = psi * units::psi;
    if (Pa > ax.stress_Pa.back() * (1.0 + 1e-12)) break;
    if (Pa >= ax.stress_Pa.front() * (1.0 - 1e-12)) out.push_back(Pa);
  }
  return out;
}

}  // namespace

void figure_api_steps(Context& cx) {
  const BaseCase& b = cx.summary.base;
  const std::string title = "Conductivity at the API 2,000-psi closure-stress steps, by mesh";
  build(cx, "api_conductivity_vs_closure_stress", title, [&](FigureData& f) -> std::optional<std::string> {
    const auto steps = api_steps_Pa(cx.ax);
    if (steps.size() < 2) {
      return fmt::format("needs ≥ 2 of the 2,000-psi steps inside the table's stress range {}–{} psi",
                         g(units::psi_from_Pa(cx.ax.stress_Pa.front())),
                         g(units::psi_from_Pa(cx.ax.stress_Pa.back())));
    }
    const design::OutUnits si{false}, field{true};
    Panel ps, pf;
    ps.title = "SI: K [µm²·cm] vs σ [MPa]";
    ps.x_label = "Closure stress σ [MPa]";
    ps.y_label = axis_label(Quantity::conductivity, si);
    pf.title = "Field: K [mD·ft] vs σ [psi]";
    pf.x_label = "Closure stress σ [psi]";
    pf.y_label = axis_label(Quantity::conductivity, field);
    std::string head = "<table class=\"api\"><tr><th>σ [psi]</th><th>σ [MPa]</th>";
    std::vector<std::vector<double>> K(steps.size());
    for (const auto& m : cx.ax.mesh) {
      head += fmt::format("<th>{} K [mD·ft]</th><th>{} K [µm²·cm]</th>", esc(m.label), esc(m.label));
      Series s1, s2;
      s1.title = s2.title = m.label;
      for (std::size_t i = 0; i < steps.size(); ++i) {
        const At a{m.label, m.d_ave_m, b.concentration_kg_m2, b.modulus_Pa, b.tau, steps[i]};
        const double K_m3 = design::conductivity_m3(cx.s, query(a));
        add_point(f, s1, ps.title, a, MPa(steps[i]), "conductivity_um2_cm", units::um2_cm_from_m3(K_m3));
        add_point(f, s2, pf.title, a, units::psi_from_Pa(steps[i]), "conductivity_mD_ft",
                  units::mD_ft_from_m3(K_m3));
        K[i].push_back(K_m3);
      }
      ps.series.push_back(std::move(s1));
      pf.series.push_back(std::move(s2));
    }
    f.html = head + "</tr>\n";
    for (std::size_t i = 0; i < steps.size(); ++i) {
      f.html +=
          fmt::format("<tr><td>{:.0f}</td><td>{:.1f}</td>", units::psi_from_Pa(steps[i]), MPa(steps[i]));
      for (const double k : K[i]) {
        f.html += fmt::format("<td>{}</td><td>{}</td>", three_figures(units::mD_ft_from_m3(k)),
                              three_figures(units::um2_cm_from_m3(k)));
      }
      f.html += "</tr>\n";
    }
    f.html += "</table>\n";
    const std::string log = log_K_axis(ps);
    log_K_axis(pf);
    // The chosen units' panel first.
    for (Panel* p : cx.u.field ? std::array{&pf, &ps} : std::array{&ps, &pf})
      f.plot.panels.push_back(std::move(*p));
    f.caption = fmt::format(
        "Read: the conductivity each mesh keeps at the closure stresses a proppant data sheet lists "
        "(2,000-psi steps, as in API RP 19D / ISO 13503-5 tests), to set beside a vendor's pack "
        "conductivity — this is the channel cell's K (pillars and open channels), not a uniform pack's. "
        "{}, {}, {} ({} pillar); K from the surrogate and Eqs. 5–12 at the steps inside the table's "
        "stress range (interpolated between its nodes). 1 µm²·cm = 33.24 mD·ft; 1 psi = 6.895 kPa.{}{}",
        conc_text(cx.u, b.concentration_kg_m2), mod_text(cx.u, b.modulus_Pa), tau_text(b.tau),
        cx.u.small_text(10e-3, 2), log, notes_text(cx, {Axis::concentration, Axis::modulus, Axis::tau}));
    return std::nullopt;
  });
}

}  // namespace chanfrac::report::detail
