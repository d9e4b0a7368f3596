// "Where this model differs from the paper": each row computed now from the table at the paper's
// conditions (mapped to the table's nearest values, as the base case is), beside the paper's number,
// which is quoted with its place in the paper and never used as a result. A comparison the table cannot
// make (an axis value it lacks, a hole) is listed with the reason.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "design/design_text.hpp"
#include "design/uncertainty.hpp"
#include "model/units.hpp"
#include "report/figure.hpp"
#include "report/html_text.hpp"

namespace chanfrac::report::detail {

namespace {

// The paper's numbers, quoted (Ma et al.; section and figure as printed). Used as text only.
constexpr double paper_K_drop_pct[3][2] = {{6.0, 52.3}, {8.0, 53.5}, {10.0, 52.4}};  // §4.2, Fig. 13

std::string base_conditions(const Context& cx) {
  const BaseCase& b = cx.summary.base;
  return fmt::format("{}, {}, {}, {}{}", mesh_text(b), conc_text(cx.u, b.concentration_kg_m2),
                     mod_text(cx.u, b.modulus_Pa), stress_text(cx.u, b.stress_Pa),
                     b.notes.empty() ? "" : " (table-nearest to the paper's)");
}

void optimum_rows(Context& cx) {
  const BaseCase& b = cx.summary.base;
  const design::Conditions c{b.mesh, b.concentration_kg_m2, b.modulus_Pa, b.stress_Pa};
  const design::Result r = design::design(cx.s, c, cx.design_options);
  std::optional<design::Uncertainty> un;
  if (cx.o.replicates > 0) {
    un = design::seed_uncertainty(cx.s, c, cx.design_options, {.replicates = cx.o.replicates});
    if (!un->spread_available) un.reset();
  }
  const auto iv = [&](double v, const design::Interval design::Uncertainty::*f) {
    return design::with_interval(v, un ? &((*un).*f) : nullptr);
  };
  cx.summary.paper.push_back({"tau_star", "optimum time ratio τ* (argmax K)", base_conditions(cx),
                              fmt::format("{}{}", iv(r.tau_star, &design::Uncertainty::tau_star),
                                          r.tau_star >= cx.ax.tau.back() ? " (the table's τ edge)" : ""),
                              "about 0.75 (§4.3, Fig. 16)", r.tau_star});
  cx.summary.paper.push_back(
      {"band", fmt::format("τ band where K ≥ {} K*", g(cx.o.band_fraction)), base_conditions(cx),
       fmt::format(
           "{} – {}{}", iv(r.band_lo, &design::Uncertainty::band_lo),
           iv(r.band_hi, &design::Uncertainty::band_hi),
           r.band_lo_at_table_edge || r.band_hi_at_table_edge ? " (clipped at the table's τ edge)" : ""),
       "about [0.5, 1.2] (§4.3; the paper does not state its f)", r.band_hi - r.band_lo});
}

double K_at(const Context& cx, double c, double sigma) {
  const BaseCase& b = cx.summary.base;
  return design::conductivity_m3(cx.s, query({b.mesh, b.mesh_coordinate_m, c, b.modulus_Pa, b.tau, sigma}));
}

void K_drop_rows(Context& cx) {
  const auto& sig = cx.ax.stress_Pa;
  if (sig.front() > 5e6 || sig.back() < 10e6) {
    cx.summary.paper_skipped.push_back(
        fmt::format("K drop from 5 to 10 MPa: the table's stress axis {}–{} MPa does not hold both",
                    g(MPa(sig.front())), g(MPa(sig.back()))));
    return;
  }
  for (const double c : cx.ax.concentration_kg_m2) {
    const double drop = 100.0 * (1.0 - K_at(cx, c, 10e6) / K_at(cx, c, 5e6));
    std::string paper = "52.3 %, 53.5 %, 52.4 % at 6, 8, 10 kg/m² (§4.2, Fig. 13)";
    for (const auto& [pc, pct] : paper_K_drop_pct) {
      if (std::abs(pc - c) < 1e-9) paper = fmt::format("{} % at {} kg/m² (§4.2, Fig. 13)", g(pct), g(pc));
    }
    const BaseCase& b = cx.summary.base;
    cx.summary.paper.push_back({fmt::format("K_drop_5_10_c{}", g(c)), "drop of K as σ rises from 5 to 10 MPa",
                                fmt::format("{}, {}, {}, {}", mesh_text(b), conc_text(cx.u, c),
                                            mod_text(cx.u, b.modulus_Pa), tau_text(b.tau)),
                                fmt::format("{:.1f} %", drop), paper, drop});
  }
}

void aperture_gap_row(Context& cx) {
  const auto& cs = cx.ax.concentration_kg_m2;
  const bool has8 = nearest(cs, 8.0).exact, has10 = nearest(cs, 10.0).exact;
  if (!has8 || !has10) {
    cx.summary.paper_skipped.push_back(
        "aperture gap between 10 and 8 kg/m² (the paper: 0.82 mm at 10 MPa, 0.39 mm at 41.4 MPa, §4.2): the "
        "table lacks 8 or 10 kg/m²");
    return;
  }
  const BaseCase& b = cx.summary.base;
  const auto w = [&](double c, double sigma) {
    return cx.s
        .evaluate(surrogate::Field::channel_aperture,
                  query({b.mesh, b.mesh_coordinate_m, c, b.modulus_Pa, b.tau, sigma}))
        .value;
  };
  for (const double sigma : {10e6, 41.4e6}) {
    const double gap = w(10.0, sigma) - w(8.0, sigma);
    cx.summary.paper.push_back(
        {fmt::format("aperture_gap_{}MPa", g(MPa(sigma))), "channel aperture at 10 minus 8 kg/m²",
         fmt::format("{}, {}, {}, {}", mesh_text(b), mod_text(cx.u, b.modulus_Pa), tau_text(b.tau),
                     stress_text(cx.u, sigma)),
         fmt::format("{:.3g} {}", cx.u.small(gap), small_unit(cx.u)),
         sigma < 20e6 ? "0.82 mm at 10 MPa (§4.2)" : "0.39 mm at 41.4 MPa (§4.2)", units::mm_from_m(gap)});
  }
}

void porosity_row(Context& cx) {
  const BaseCase& b = cx.summary.base;
  std::vector<double> phi, sig;  // the open (finite) values along σ; closed cells have none
  for (const double sigma : cx.ax.stress_Pa) {
    const double v =
        cx.s.evaluate(surrogate::Field::porosity,
                      query({b.mesh, b.mesh_coordinate_m, b.concentration_kg_m2, b.modulus_Pa, b.tau, sigma}))
            .value;
    if (std::isfinite(v)) phi.push_back(v), sig.push_back(sigma);
  }
  if (phi.size() < 2) throw std::invalid_argument("fewer than two open stresses at the base case");
  const auto imin = static_cast<std::size_t>(std::min_element(phi.begin(), phi.end()) - phi.begin());
  const double rise = phi.back() - phi[imin];
  std::string model;
  if (imin > 0 && imin + 1 < phi.size() && rise > 0.0) {
    model = fmt::format("decreases to {:.3f} at {}, then rises by {:.3f} to {}", phi[imin],
                        stress_text(cx.u, sig[imin]), rise, stress_text(cx.u, sig.back()));
  } else if (imin + 1 == phi.size()) {
    model = fmt::format("decreases monotonically, {:.3f} → {:.3f} over {} … {} (no turn-up)", phi.front(),
                        phi.back(), stress_text(cx.u, sig.front()), stress_text(cx.u, sig.back()));
  } else {
    model =
        fmt::format("rises from its value at the smallest stress, {:.3f} → {:.3f} over {} … {}", phi.front(),
                    phi.back(), stress_text(cx.u, sig.front()), stress_text(cx.u, sig.back()));
  }
  cx.summary.paper.push_back(
      {"porosity_trend", "pillar porosity as the fracture closes",
       fmt::format("{}, {}, {}, {}", mesh_text(b), conc_text(cx.u, b.concentration_kg_m2),
                   mod_text(cx.u, b.modulus_Pa), tau_text(b.tau)),
       model, "first decreases, then increases (pillar breakdown; Figs. 12, 14, §5.1)", rise});
}

void bond_row(Context& cx) {
  const BaseCase& b = cx.summary.base;
  const double sigma = cx.ax.stress_Pa.back();
  const auto fraction = [&](double tau) {
    const surrogate::Query q =
        query({b.mesh, b.mesh_coordinate_m, b.concentration_kg_m2, b.modulus_Pa, tau, sigma});
    using surrogate::Field;
    const double bonds = cx.s.evaluate(Field::initial_bonds, q).value;
    return (cx.s.evaluate(Field::tensile_failures, q).value + cx.s.evaluate(Field::shear_failures, q).value) /
           bonds;
  };
  const double lo = fraction(cx.ax.tau.front()), hi = fraction(cx.ax.tau.back());
  cx.summary.paper.push_back(
      {"bond_failures", "bond-failure fraction (tensile + shear) / initial bonds",
       fmt::format("{}, {}, {}, {} (the table's largest)", mesh_text(b),
                   conc_text(cx.u, b.concentration_kg_m2), mod_text(cx.u, b.modulus_Pa),
                   stress_text(cx.u, sigma)),
       fmt::format("{:.1f} % at {}, {:.1f} % at {}", 100.0 * lo, tau_text(cx.ax.tau.front()), 100.0 * hi,
                   tau_text(cx.ax.tau.back())),
       "many failures, falling steeply as τ grows (Figs. 14, 21, 22)", lo});
}

void field_rows(Context& cx) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  int channel = 0, in_band = 0, pumped = 0;
  for (const auto& w : cx.summary.wells) {
    if (!w.result || w.result->conventional) continue;
    ++channel;
    if (w.result->production)
      lo = std::min(lo, w.result->production->ratio), hi = std::max(hi, w.result->production->ratio);
    if (w.result->pumped_in_band) ++pumped, in_band += *w.result->pumped_in_band ? 1 : 0;
  }
  if (channel == 0) return;
  if (lo <= hi) {
    cx.summary.paper.push_back(
        {"production_ratio", "production ratio channel / conventional (per channel well)",
         "the wells of the well file (summary table)",
         lo == hi ? fmt::format("{:.2f}", lo) : fmt::format("{:.2f}–{:.2f}", lo, hi),
         "2.6–2.9 × the conventional wells' oil, Shengli A11, 90–360 days (Fig. 24, field data)", lo});
  }
  if (pumped > 0) {
    cx.summary.paper.push_back(
        {"pumped_in_band", "pumped τ of the channel wells inside the model's band",
         "the wells of the well file (summary table)", fmt::format("{} of {}", in_band, pumped),
         "pumped 1.11–1.13, inside the paper's range [0.5, 1.2] (§5.3)", static_cast<double>(in_band)});
  }
}

}  // namespace

void paper_comparison(Context& cx) {
  const std::vector<std::pair<const char*, std::function<void(Context&)>>> rows{
      {"τ* and band", optimum_rows},    {"K drop 5→10 MPa", K_drop_rows}, {"aperture gap", aperture_gap_row},
      {"porosity trend", porosity_row}, {"bond failures", bond_row},      {"field", field_rows}};
  for (const auto& [name, fill] : rows) {
    try {
      fill(cx);
    } catch (const surrogate::OutOfTable& e) {
      cx.summary.paper_skipped.push_back(fmt::format("{}: the table cannot answer: {}", name, e.what()));
    } catch (const std::invalid_argument& e) {
      cx.summary.paper_skipped.push_back(fmt::format("{}: {}", name, e.what()));
    }
  }
}

std::string paper_html(const Summary& sum) {
  std::string h =
      "<p>Every value in the <i>model</i> column is computed now from this table (surrogate + design, at the "
      "conditions given); the <i>paper</i> column quotes the paper's number with its place in the paper, "
      "for comparison only.</p>\n<table class=\"paper\"><tr><th>finding</th><th>conditions (model)</th>"
      "<th>model (this table)</th><th>paper (quoted)</th></tr>\n";
  for (const auto& r : sum.paper) {
    h += fmt::format("<tr id=\"paper-{}\"><td>{}</td><td>{}</td><td><b>{}</b></td><td>{}</td></tr>\n",
                     esc(r.id), esc(r.finding), esc(r.conditions), esc(r.model), esc(r.paper));
  }
  h += "</table>\n";
  if (!sum.paper_skipped.empty()) {
    h += "<p>Not compared:</p><ul>\n";
    for (const auto& s : sum.paper_skipped) h += "<li>" + esc(s) + "</li>\n";
    h += "</ul>\n";
  }
  return h;
}

}  // namespace chanfrac::report::detail
