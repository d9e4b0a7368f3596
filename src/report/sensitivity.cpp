// Sensitivity of the report: tornado of K* and τ* around the base point, Sobol indices over the table's
// domain. K*, τ* from design::optimum, K at fixed τ from design::conductivity_m3.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "model/units.hpp"
#include "report/figure.hpp"
#include "report/sobol.hpp"

namespace chanfrac::report::detail {

// ---------------------------------------------------------------------------------------------------
// Sensitivity: tornado and Sobol.

namespace {

struct Factor {
  std::string name;
  std::string unit;
  double scale;              // SI → display
  std::vector<double> axis;  // table values (SI)
  double base;
  std::function<void(At&, double)> set;
};

std::vector<Factor> factors(const surrogate::Axes& ax, const BaseCase& b) {
  std::vector<double> d;
  for (const auto& m : ax.mesh) d.push_back(m.d_ave_m);
  return {
      {"σ", "MPa", 1e-6, ax.stress_Pa, b.stress_Pa, [](At& a, double v) { a.sigma = v; }},
      {"E", "GPa", 1e-9, ax.modulus_Pa, b.modulus_Pa, [](At& a, double v) { a.E = v; }},
      {"d_ave", "mm", 1e3, d, b.mesh_coordinate_m, [](At& a, double v) { a.d_ave_m = v; }},
      {"c", "kg/m²", 1.0, ax.concentration_kg_m2, b.concentration_kg_m2, [](At& a, double v) { a.c = v; }},
  };
}

/// A bar row's effect: its largest |change|.
double bar_effect(const BarRow& r) {
  double e = 0.0;
  for (const double v : r.values) e = std::max(e, std::abs(v));
  return e;
}

}  // namespace

void sort_by_effect(std::vector<BarRow>& rows) {
  std::stable_sort(rows.begin(), rows.end(),
                   [](const BarRow& x, const BarRow& y) { return bar_effect(x) > bar_effect(y); });
}

std::vector<FactorStep> factor_steps(const std::vector<double>& axis, double base) {
  const double lo_edge = axis.front(), hi_edge = axis.back();
  const std::size_t ib = nearest(axis, base).index;
  FactorStep pct{"±10 %", std::max(0.9 * base, lo_edge), std::min(1.1 * base, hi_edge), ""};
  if (pct.lo > 0.9 * base || pct.hi < 1.1 * base) pct.note = "clamped to the table's range";
  FactorStep node{"± one table step", axis[ib == 0 ? 0 : ib - 1], axis[std::min(ib + 1, axis.size() - 1)],
                  ""};
  if (ib == 0 || ib + 1 == axis.size()) node.note = "base at the table edge: one side stays at the base";
  return {pct, node};
}

void sensitivity_tornado(Context& cx) {
  const BaseCase& b = cx.summary.base;
  const std::string title = "Sensitivity: tornado of K* and τ* around the base point";
  build(cx, "sensitivity_tornado", title, [&](FigureData& f) -> std::optional<std::string> {
    if (cx.ax.tau.size() < 2) return needs("τ", cx.ax.tau.size());
    At base = base_at(b);
    base.mesh.clear();  // the mesh moves through d_ave
    const design::Optimum o0 = design::optimum(cx.s, query(base), cx.sensitivity_options);
    const std::string Kq = "K_star_" + K_key(cx.u);
    f.rows.push_back({"base", "base", base, Kq, K_shown(cx.u, o0.K_star_m3)});
    f.rows.push_back({"base", "base", base, "tau_star", o0.tau_star});
    Panel pk, pt;
    pk.title = "K* change (largest effect on top)";
    pk.x_label = "Change of K* from the base point [%]";
    pk.y_label = "";
    pt.title = "τ* change (largest effect on top)";
    pt.x_label = "Change of τ* from the base point [%]";
    pt.y_label = "";
    pk.bar_titles = pt.bar_titles = {"factor low", "factor high"};
    std::string skipped;
    for (const auto& fac : factors(cx.ax, b)) {
      if (fac.axis.size() < 2) {
        skipped += fmt::format(" {} not varied (one table value).", fac.name);
        continue;
      }
      const std::vector<FactorStep> steps = factor_steps(fac.axis, fac.base);
      for (const auto& st : steps) {
        At lo = base, hi = base;
        fac.set(lo, st.lo);
        fac.set(hi, st.hi);
        const design::Optimum ol = design::optimum(cx.s, query(lo), cx.sensitivity_options);
        const design::Optimum oh = design::optimum(cx.s, query(hi), cx.sensitivity_options);
        const std::string row = fmt::format("{} {}", fac.name, st.label);
        // d_ave moves the table's mesh coordinate; the row shows the sieve d_ave the model used there.
        const auto shown = [&](double v) {
          return fac.name == "d_ave" ? design::analytic_d_ave_m(cx.s, v) : v;
        };
        TornadoRow tr{fac.name,     st.label,    shown(st.lo), shown(st.hi), ol.K_star_m3,
                      oh.K_star_m3, ol.tau_star, oh.tau_star,  st.note,      o0.K_star_m3};
        cx.summary.tornado.push_back(tr);
        const auto pct = [](double v, double v0) { return 100.0 * (v - v0) / v0; };
        pk.bars.push_back({row, {pct(ol.K_star_m3, o0.K_star_m3), pct(oh.K_star_m3, o0.K_star_m3)}});
        pt.bars.push_back({row, {pct(ol.tau_star, o0.tau_star), pct(oh.tau_star, o0.tau_star)}});
        for (const auto& [at, o, side] : {std::tuple{lo, ol, "low"}, std::tuple{hi, oh, "high"}}) {
          const std::string series = fmt::format("{} {}", row, side);
          f.rows.push_back({"K* change", series, at, Kq, K_shown(cx.u, o.K_star_m3)});
          f.rows.push_back({"K* change", series, at, "K_star_change_pct", pct(o.K_star_m3, o0.K_star_m3)});
          f.rows.push_back({"τ* change", series, at, "tau_star", o.tau_star});
          f.rows.push_back({"τ* change", series, at, "tau_star_change_pct", pct(o.tau_star, o0.tau_star)});
        }
      }
    }
    if (pk.bars.empty()) return std::string("no factor has ≥ 2 table values");
    sort_by_effect(pk.bars);
    sort_by_effect(pt.bars);
    std::stable_sort(
        cx.summary.tornado.begin(), cx.summary.tornado.end(),
        [](const TornadoRow& x, const TornadoRow& y) { return tornado_effect(x) > tornado_effect(y); });
    f.plot.panels.push_back(std::move(pk));
    f.plot.panels.push_back(std::move(pt));
    f.plot.panel_height_px = 480;
    f.caption = fmt::format(
        "Read: the top bar is the factor that moves the answer most; a factor near zero can be left at a "
        "rough estimate. Rows are sorted by their largest change, each panel by its own quantity. "
        "Base point: d_ave = {} ({}), {}, {}, {}: K* = {} {} at τ* = {}. Each factor is moved "
        "down and up by 10 % (clamped to the table's range) and by one table step, the others held; bars "
        "are the change of K* and τ* in % of the base value; K* = max over the table's τ range of K(τ), "
        "τ* its argmax (design::optimum, the design's own search). The mesh is moved through d_ave, "
        "interpolated between the table's meshes.{}{}",
        cx.u.small_text(b.d_ave_m), b.mesh, conc_text(cx.u, b.concentration_kg_m2),
        mod_text(cx.u, b.modulus_Pa), stress_text(cx.u, b.stress_Pa), g(K_shown(cx.u, o0.K_star_m3)),
        K_unit(cx.u), g(o0.tau_star), skipped,
        notes_text(cx, {Axis::mesh, Axis::concentration, Axis::modulus, Axis::stress}));
    return std::nullopt;
  });
}

void sensitivity_sobol(Context& cx) {
  const auto& ax = cx.ax;
  const BaseCase& b = cx.summary.base;
  const std::string title = "Sensitivity: Sobol first-order and total indices";
  // Read: the share of K's variance over the whole table each input explains (alone: S_i; with its
  // interactions: ST_i).
  build(cx, "sensitivity_sobol", title, [&](FigureData& f) -> std::optional<std::string> {
    if (ax.tau.size() < 2) return needs("τ", ax.tau.size());
    // Inputs: the table axes with ≥ 2 values, uniform over their range; the mesh is a discrete input
    // (each table mesh equally likely).
    struct Input {
      std::string name;
      std::function<void(At&, double)> set;  // u ∈ [0, 1)
    };
    std::vector<Input> inputs;
    if (ax.mesh.size() >= 2) {
      inputs.push_back({"mesh", [&ax](At& a, double u) {
                          const auto n = ax.mesh.size();
                          const auto i =
                              std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
                          a.mesh = ax.mesh[i].label;
                          a.d_ave_m = ax.mesh[i].d_ave_m;
                        }});
    }
    const auto uniform = [](const std::vector<double>& axis, double u) {
      return axis.front() + u * (axis.back() - axis.front());
    };
    if (ax.concentration_kg_m2.size() >= 2)
      inputs.push_back({"c", [&](At& a, double u) { a.c = uniform(ax.concentration_kg_m2, u); }});
    if (ax.modulus_Pa.size() >= 2)
      inputs.push_back({"E", [&](At& a, double u) { a.E = uniform(ax.modulus_Pa, u); }});
    if (ax.stress_Pa.size() >= 2)
      inputs.push_back({"σ", [&](At& a, double u) { a.sigma = uniform(ax.stress_Pa, u); }});
    if (inputs.empty()) return std::string("no axis other than τ has ≥ 2 values");
    std::vector<std::string> names;
    for (const auto& in : inputs) names.push_back(in.name);

    const auto point = [&](std::span<const double> u) {
      At a = base_at(b);
      for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i].set(a, u[i]);
      return a;
    };
    const auto guarded = [](const std::function<double()>& fn) {
      try {
        return fn();
      } catch (const surrogate::OutOfTable&) {
        return std::numeric_limits<double>::quiet_NaN();  // a table hole: the row is dropped
      }
    };
    const UnitModel k_star = [&](std::span<const double> u) {
      return guarded([&] {
        return K_shown(cx.u, design::optimum(cx.s, query(point(u)), cx.sensitivity_options).K_star_m3);
      });
    };
    const UnitModel k_fixed = [&](std::span<const double> u) {
      return guarded([&] { return K_shown(cx.u, design::conductivity_m3(cx.s, query(point(u)))); });
    };
    const std::string fixed_name = fmt::format("K at τ = {}", g(b.tau));
    const std::vector<std::pair<std::string, const UnitModel*>> outputs{{"K*", &k_star},
                                                                        {fixed_name, &k_fixed}};
    for (const auto& [name, model] : outputs) {
      SobolReport rep{name, names,
                      sobol_indices(*model, inputs.size(), cx.o.sobol_samples, cx.o.sobol_tolerance)};
      Panel p;
      p.title =
          fmt::format("{} ({} rows, change N→2N {})", name, 2 * cx.o.sobol_samples, g(rep.result.max_change));
      p.x_label = "Sobol index [-]";
      p.bar_titles = {"first order S_i", "total ST_i"};
      for (std::size_t i = 0; i < names.size(); ++i) {
        p.bars.push_back({names[i], {rep.result.at_2n.first_order[i], rep.result.at_2n.total[i]}});
        for (const auto* e : {&rep.result.at_n, &rep.result.at_2n}) {
          const std::string series = fmt::format("{} N={}", names[i], e->samples);
          f.rows.push_back({name, series, std::nullopt, "S1", e->first_order[i]});
          f.rows.push_back({name, series, std::nullopt, "ST", e->total[i]});
        }
      }
      f.rows.push_back({name, "convergence", std::nullopt, "max_change", rep.result.max_change});
      f.plot.panels.push_back(std::move(p));
      cx.summary.sobol.push_back(std::move(rep));
    }
    f.caption = fmt::format(
        "Inputs uniform over the table's domain (mesh: each table mesh equally likely; c, E, σ: uniform "
        "between the first and last axis value; an axis with one value stays at it), τ optimised for K* "
        "and held at the base τ = {} for K at fixed τ. Saltelli (2010) first-order and Jansen total "
        "estimators on GSL Sobol quasi-random sample matrices A, B (N = {} and 2N = {} rows, N(d + 2) "
        "model runs each); bars show the 2N estimate. Convergence: max |index(2N) − index(N)| compared "
        "with the tolerance {} (see the tables below). K in {}.{}",
        g(b.tau), cx.o.sobol_samples, 2 * cx.o.sobol_samples, g(cx.o.sobol_tolerance), K_unit(cx.u),
        notes_text(cx, {Axis::tau}));
    return std::nullopt;
  });
}

}  // namespace chanfrac::report::detail
