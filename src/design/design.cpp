// τ-band design: dense scan and NLopt DIRECT-L (global) + BOBYQA (local) for τ*, GSL Brent for the band edges
// (method in the header).
#include "design/design.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "design/nlopt.hpp"
#include "design/recommend.hpp"
#include "design/uncertainty.hpp"
#include "model/gsl.hpp"
#include "model/mesh.hpp"
#include "model/units.hpp"
#include "text/number.hpp"

namespace chanfrac::design {

namespace {

using nlopt::Maximum;
using surrogate::Query;

Query query_at(const Conditions& c, double tau) {
  Query q;
  q.mesh = c.mesh;
  q.concentration_kg_m2 = c.concentration_kg_m2;
  q.modulus_Pa = c.modulus_Pa;
  q.tau = tau;
  q.stress_Pa = c.stress_Pa;
  return q;
}

/// K at a table node: 0 where the fracture closed, else the model at the node's φ, w_f, the sieve d_ave of
/// its mesh and its τ.
double node_K(const surrogate::Table& t, const surrogate::NodeRef& n) {
  if (n.closed) return 0.0;
  using surrogate::Field;
  return model::evaluate(t.at(Field::porosity, n.flat), t.at(Field::channel_aperture, n.flat),
                         model::d_ave_m(t.axes.mesh[n.index[0]].label),
                         model::r_over_l_from_tau(t.axes.tau[n.index[3]]))
      .K;
}

/// K(τ) and the curve points at a fixed (mesh, c, E, σ); collects extrapolation notes (each once).
struct Evaluator {
  const surrogate::Surrogate& s;
  Query base;  ///< τ replaced per evaluation
  bool allow_extrapolation;
  double d_ave_m;
  double initial_height_m;
  std::vector<std::string> notes;

  Evaluator(const surrogate::Surrogate& sur, Query q, bool extrapolate)
      : s(sur),
        base(std::move(q)),
        allow_extrapolation(extrapolate),
        d_ave_m(analytic_d_ave_m(sur, base.mesh)),
        initial_height_m(sur.table().provenance.initial_pillar_height_m) {}

  Query at(double tau) const {
    Query q = base;
    q.tau = tau;
    return q;
  }

  surrogate::Value value(surrogate::Field f, const Query& q, bool& extrapolated) {
    const surrogate::Value v = s.evaluate(f, q, allow_extrapolation);
    note(v, extrapolated);
    return v;
  }

  double field(surrogate::Field f, const Query& q, bool& extrapolated) {
    return value(f, q, extrapolated).value;
  }

  void note(const surrogate::Value& v, bool& extrapolated) {
    if (!v.extrapolated) return;
    extrapolated = true;
    if (std::find(notes.begin(), notes.end(), v.note) == notes.end()) notes.push_back(v.note);
  }

  /// K where the query's cell has a closed corner (docs/formats.md "Node states"): K itself
  /// interpolated over the stencil, node_K at each node (0 where closed).
  double closed_cell_K(const Query& q, bool& extrapolated) {
    const surrogate::Table& t = s.table();
    const surrogate::Value v = s.evaluate_nodes(
        q, [&t](const surrogate::NodeRef& n) { return node_K(t, n); }, allow_extrapolation);
    note(v, extrapolated);
    return v.value;
  }

  /// K(τ) only (two interpolations): what the optimiser and the root finder call.
  double K(double tau) {
    const Query q = at(tau);
    bool ex = false;
    const surrogate::Value phi = value(surrogate::Field::porosity, q, ex);
    if (phi.closed_cell) return closed_cell_K(q, ex);
    const double w = field(surrogate::Field::channel_aperture, q, ex);
    return model::evaluate(phi.value, w, d_ave_m, model::r_over_l_from_tau(tau)).K;
  }

  CurvePoint point(double tau) {
    using surrogate::Field;
    const Query q = at(tau);
    CurvePoint p{};
    p.tau = tau;
    const surrogate::Value phi = value(Field::porosity, q, p.extrapolated);
    p.porosity = phi.value;
    p.aperture_m = field(Field::channel_aperture, q, p.extrapolated);
    if (phi.closed_cell) {
      // No fields at a closed corner: K from the closed-cell rule, the indicators undefined (NaN).
      const double nan = std::nan("");
      p.closed = true;
      p.k = model::Conductivity{.k_p = nan, .k_f = nan, .k_0 = nan, .K = closed_cell_K(q, p.extrapolated)};
      p.bond_failure_fraction = nan;
      p.height_retention = nan;
      return p;
    }
    p.k = model::evaluate(p.porosity, p.aperture_m, d_ave_m, model::r_over_l_from_tau(tau));
    const double tensile = field(Field::tensile_failures, q, p.extrapolated);
    const double shear = field(Field::shear_failures, q, p.extrapolated);
    const double bonds = field(Field::initial_bonds, q, p.extrapolated);
    p.bond_failure_fraction = bonds > 0.0 ? (tensile + shear) / bonds : std::nan("");
    p.height_retention = field(Field::pillar_height, q, p.extrapolated) / initial_height_m;
    return p;
  }
};

void check_options(const Options& o) {
  if (!(o.band_fraction > 0.0 && o.band_fraction < 1.0)) {
    std::ostringstream m;
    m << "band fraction f = " << o.band_fraction << " is outside the allowed range (0, 1)";
    throw std::invalid_argument(m.str());
  }
  if (o.samples < 2) {
    throw std::invalid_argument("design samples = " + std::to_string(o.samples) + " must be >= 2");
  }
  if (o.global_evaluations < 10) {
    throw std::invalid_argument("design global evaluations = " + std::to_string(o.global_evaluations) +
                                " must be >= 10");
  }
}

void check_conditions(const Conditions& c) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      std::ostringstream m;
      m << name << " = " << v << " must be > 0";
      throw std::invalid_argument(m.str());
    }
  };
  positive(c.stress_Pa, "closure stress [Pa]");
  positive(c.modulus_Pa, "rock modulus [Pa]");
  positive(c.concentration_kg_m2, "proppant concentration [kg/m^2]");
  if (c.mesh.empty()) throw std::invalid_argument("proppant mesh is empty");
}

std::string fmt_num(double v, int precision = 4) { return text::significant(v, precision); }

/// The table's τ axis [τ_0, τ_n], checked to lie inside Eq. 5's domain.
std::pair<double, double> tau_range(const surrogate::Surrogate& s) {
  const auto& taus = s.table().axes.tau;
  if (taus.empty()) throw std::invalid_argument("design: the table has an empty tau axis");
  const double t0 = taus.front();
  const double t1 = taus.back();
  if (!(t0 > 0.0 && t1 < model::tau_max && t1 > t0)) {
    throw std::invalid_argument("design: the table's tau axis [" + fmt_num(t0) + ", " + fmt_num(t1) +
                                "] must lie inside (0, " + fmt_num(model::tau_max) +
                                ") and span an interval");
  }
  return {t0, t1};
}

/// The global stage's grid: the table's τ nodes plus `samples` even points, sorted, duplicates removed.
std::vector<double> tau_grid(const surrogate::Surrogate& s, int samples) {
  const auto [t0, t1] = tau_range(s);
  const auto& taus = s.table().axes.tau;
  std::vector<double> grid(taus.begin(), taus.end());
  for (int i = 0; i < samples; ++i) grid.push_back(t0 + (t1 - t0) * i / (samples - 1));
  std::sort(grid.begin(), grid.end());
  grid.erase(
      std::unique(grid.begin(), grid.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
      grid.end());
  return grid;
}

/// τ* from K sampled on the grid: BOBYQA from every grid maximum within 2 % of the best, each bounded by
/// its grid neighbours; then DIRECT-L over the whole range (catches a narrow peak between grid points),
/// polished locally inside its grid interval. The best of all.
Maximum find_optimum(Evaluator& ev, const std::vector<double>& grid, const std::vector<double>& Ks,
                     int global_evaluations) {
  const std::function<double(double)> K = [&ev](double tau) { return ev.K(tau); };
  const std::size_t n = grid.size();
  const std::size_t best = static_cast<std::size_t>(std::max_element(Ks.begin(), Ks.end()) - Ks.begin());
  Maximum top{grid[best], Ks[best]};
  for (std::size_t i = 0; i < n; ++i) {
    const bool local_max = (i == 0 || Ks[i] >= Ks[i - 1]) && (i + 1 == n || Ks[i] >= Ks[i + 1]);
    if (!local_max || Ks[i] < 0.98 * Ks[best]) continue;
    const Maximum m =
        nlopt::maximise_local(K, grid[i == 0 ? 0 : i - 1], grid[i + 1 == n ? n - 1 : i + 1], grid[i]);
    if (m.f > top.f) top = m;
  }
  const Maximum g0 = nlopt::maximise_global(K, grid.front(), grid.back(), global_evaluations);
  if (g0.f > 0.98 * top.f) {
    const auto k = static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), g0.x) - grid.begin());
    const double lo = grid[k == 0 ? 0 : k - 1];
    const double hi = grid[k >= n ? n - 1 : k];
    const Maximum m = nlopt::maximise_local(K, std::min(lo, g0.x), std::max(hi, g0.x), g0.x);
    if (m.f > top.f) top = m;
    if (g0.f > top.f) top = g0;
  }
  return top;
}

/// Band edges: walk out from τ* along the grid (K sampled there, Ks) to the first point with K < f K*,
/// then Brent in that interval; clipped (and flagged) at the table's τ edges.
void find_band(Evaluator& ev, const std::vector<double>& grid, const std::vector<double>& Ks, double f,
               Band& b) {
  const double target = f * b.K_star_m3;
  const std::function<double(double)> g = [&ev, target](double tau) { return ev.K(tau) - target; };
  const std::size_t n = grid.size();
  const auto above = std::upper_bound(grid.begin(), grid.end(), b.tau_star);
  std::size_t j = static_cast<std::size_t>(above - grid.begin());  // first grid point > τ*
  while (j < n && Ks[j] >= target) ++j;
  if (j == n) {
    b.band_hi = grid.back();
    b.band_hi_at_table_edge = true;
  } else {
    const double a = (j == 0 || grid[j - 1] < b.tau_star) ? b.tau_star : grid[j - 1];
    b.band_hi = model::gsl::brent_root(g, a, grid[j], 1e-10);
  }
  std::ptrdiff_t i = static_cast<std::ptrdiff_t>(above - grid.begin()) - 1;  // last grid point ≤ τ*
  while (i >= 0 && Ks[static_cast<std::size_t>(i)] >= target) --i;
  if (i < 0) {
    b.band_lo = grid.front();
    b.band_lo_at_table_edge = true;
  } else {
    const auto iu = static_cast<std::size_t>(i);
    const double e = (iu + 1 >= n || grid[iu + 1] > b.tau_star) ? b.tau_star : grid[iu + 1];
    b.band_lo = model::gsl::brent_root(g, grid[iu], e, 1e-10);
  }
}

void add_warnings(const Evaluator& ev, const std::vector<double>& grid, Result& r) {
  const double f = r.band_fraction;
  const double t0 = grid.front(), t1 = grid.back();
  if (r.lambda < lambda_screen) {
    r.warnings.push_back("lambda = E/sigma = " + fmt_num(r.lambda, 3) + " < " + fmt_num(lambda_screen) +
                         ": the screen quoted in paper 5.2 (Schlumberger 2012) calls such reservoirs "
                         "unsuitable for channel fracturing (the paper itself finds conductivity not "
                         "negligible at lambda = 100-200 for soft rock); shown as a warning only");
  }
  if (r.band_hi_at_table_edge) {
    r.warnings.push_back("K stays above " + fmt_num(f) + " K* up to the table's tau edge " + fmt_num(t1) +
                         ": band clipped there (the true upper edge lies beyond the table)");
  }
  if (r.band_lo_at_table_edge) {
    r.warnings.push_back("K stays above " + fmt_num(f) + " K* down to the table's tau edge " + fmt_num(t0) +
                         ": band clipped there (the true lower edge lies beyond the table)");
  }
  if (std::abs(r.tau_star - t0) < 1e-6 || std::abs(r.tau_star - t1) < 1e-6) {
    r.warnings.push_back("tau* = " + fmt_num(r.tau_star) +
                         " sits on the table's tau edge: the true optimum may lie outside the table");
  }
  for (const auto& note : ev.notes) {
    r.extrapolated = true;
    r.warnings.push_back("extrapolated (clamped to the table's edge): " + note);
  }
}

}  // namespace

double analytic_d_ave_m(const surrogate::Surrogate& s, const std::variant<std::string, double>& mesh) {
  if (const auto* label = std::get_if<std::string>(&mesh)) return model::d_ave_m(*label);
  const double x = std::get<double>(mesh);
  const auto& nodes = s.table().axes.mesh;
  if (nodes.empty()) throw std::invalid_argument("design: the table has an empty mesh axis");
  const auto sieve = [&nodes](std::size_t i) { return model::d_ave_m(nodes[i].label); };
  if (nodes.size() == 1) return x * sieve(0) / nodes[0].d_ave_m;
  std::size_t i = 0;  // interval [i, i+1] holding x, the end intervals extended
  while (i + 2 < nodes.size() && x > nodes[i + 1].d_ave_m) ++i;
  const double u = (x - nodes[i].d_ave_m) / (nodes[i + 1].d_ave_m - nodes[i].d_ave_m);
  return sieve(i) + u * (sieve(i + 1) - sieve(i));
}

double conductivity_m3(const surrogate::Surrogate& s, const Query& q, bool allow_extrapolation) {
  Evaluator ev(s, q, allow_extrapolation);
  return ev.K(q.tau);
}

Optimum optimum(const surrogate::Surrogate& s, const Query& q, const Options& o) {
  check_options(o);
  const std::vector<double> grid = tau_grid(s, o.samples);
  Evaluator ev(s, q, o.allow_extrapolation);
  std::vector<double> Ks;
  Ks.reserve(grid.size());
  for (const double tau : grid) Ks.push_back(ev.K(tau));
  const Maximum m = find_optimum(ev, grid, Ks, o.global_evaluations);
  return {m.x, m.f};
}

Band tau_band(const surrogate::Surrogate& s, const Conditions& c, const Options& o) {
  check_options(o);
  check_conditions(c);
  const std::vector<double> grid = tau_grid(s, o.samples);
  Evaluator ev(s, query_at(c, grid.front()), o.allow_extrapolation);
  std::vector<double> Ks;
  Ks.reserve(grid.size());
  for (const double tau : grid) Ks.push_back(ev.K(tau));
  const Maximum m = find_optimum(ev, grid, Ks, o.global_evaluations);
  Band b{};
  b.tau_star = m.x;
  b.K_star_m3 = m.f;
  find_band(ev, grid, Ks, o.band_fraction, b);
  return b;
}

CurvePoint evaluate_at(const surrogate::Surrogate& s, const Conditions& c, double tau, const Options& o) {
  check_conditions(c);
  Evaluator ev(s, query_at(c, tau), o.allow_extrapolation);
  return ev.point(tau);
}

Result design(const surrogate::Surrogate& s, const Conditions& c, const Options& o) {
  check_options(o);
  check_conditions(c);
  const std::vector<double> grid = tau_grid(s, o.samples);
  Evaluator ev(s, query_at(c, grid.front()), o.allow_extrapolation);
  Result r{};
  r.conditions = c;
  r.band_fraction = o.band_fraction;
  r.lambda = model::lambda_ratio(c.modulus_Pa, c.stress_Pa);
  r.curve.reserve(grid.size());
  std::vector<double> Ks;
  for (const double tau : grid) {
    r.curve.push_back(ev.point(tau));
    Ks.push_back(r.curve.back().k.K);
  }
  const Maximum top = find_optimum(ev, grid, Ks, o.global_evaluations);
  Band b{};
  b.tau_star = top.x;
  b.K_star_m3 = top.f;
  find_band(ev, grid, Ks, r.band_fraction, b);
  r.tau_star = b.tau_star;
  r.K_star_m3 = b.K_star_m3;
  r.band_lo = b.band_lo;
  r.band_hi = b.band_hi;
  r.band_lo_at_table_edge = b.band_lo_at_table_edge;
  r.band_hi_at_table_edge = b.band_hi_at_table_edge;
  const Recommendation rec = recommend(
      r.curve, [&ev](double tau) { return ev.point(tau); }, r.tau_star, r.band_hi, ev.d_ave_m, o.stability);
  r.tau_recommended = rec.tau;
  r.recommendation_rule = recommendation_rule(o.stability);
  r.recommendation_reason = rec.reason;
  if (rec.which == RecommendationCase::kNoStableInBand)
    r.warnings.push_back("recommended tau: " + rec.reason);
  r.at_star = ev.point(r.tau_star);
  r.at_lo = ev.point(r.band_lo);
  r.at_hi = ev.point(r.band_hi);
  r.at_recommended = ev.point(r.tau_recommended);
  add_warnings(ev, grid, r);
  if (o.uncertainty) r.uncertainty = seed_uncertainty(s, c, o, *o.uncertainty);
  return r;
}

}  // namespace chanfrac::design
