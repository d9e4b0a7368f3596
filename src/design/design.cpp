// τ-band design: dense scan and NLopt DIRECT-L (global) + BOBYQA (local) for τ*, GSL Brent for the band edges
// (method in the header).
#include "design/design.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "model/units.hpp"

namespace chanfrac::design {

namespace {

// ---------------------------------------------------------------------------------------------------
// NLopt, wrapped the RAII way: the handle is owned by a unique_ptr, the objective is a std::function
// called through a C trampoline that never lets an exception escape into NLopt's frames (it is stored,
// NLopt is told to stop, and the exception is rethrown once nlopt_optimize has returned).

struct NloptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using NloptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDeleter>;

struct NloptCall {
  const std::function<double(double)>* f;
  nlopt_opt opt;
  std::exception_ptr error;
};

double nlopt_trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto* call = static_cast<NloptCall*>(data);
  (void)n;
  (void)grad;  // derivative-free algorithms only
  try {
    return (*call->f)(x[0]);
  } catch (...) {
    call->error = std::current_exception();
    nlopt_force_stop(call->opt);
    return 0.0;
  }
}

void nlopt_check(nlopt_result r, const char* what) {
  if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED && r != NLOPT_FORCED_STOP) {
    throw std::runtime_error(std::string("NLopt ") + what + " failed: " + nlopt_result_to_string(r));
  }
}

struct Maximum {
  double x;
  double f;
};

constexpr int global_evaluations = 120;  // DIRECT-L budget over [τ_0, τ_n]

/// Maximise f on [lo, hi] from x0 with NLopt LN_BOBYQA (derivative-free, bounded).
Maximum maximise_local(const std::function<double(double)>& f, double lo, double hi, double x0) {
  NloptHandle opt(nlopt_create(NLOPT_LN_BOBYQA, 1));
  if (!opt) throw std::runtime_error("NLopt: cannot create an LN_BOBYQA optimiser");
  NloptCall call{&f, opt.get(), nullptr};
  nlopt_check(nlopt_set_lower_bounds1(opt.get(), lo), "set_lower_bounds");
  nlopt_check(nlopt_set_upper_bounds1(opt.get(), hi), "set_upper_bounds");
  nlopt_check(nlopt_set_max_objective(opt.get(), nlopt_trampoline, &call), "set_max_objective");
  nlopt_check(nlopt_set_xtol_abs1(opt.get(), 1e-9), "set_xtol_abs");
  nlopt_check(nlopt_set_maxeval(opt.get(), 200), "set_maxeval");
  const double step = 0.25 * (hi - lo);
  nlopt_check(nlopt_set_initial_step(opt.get(), &step), "set_initial_step");
  double x = std::clamp(x0, lo, hi);
  double fx = 0.0;
  const nlopt_result r = nlopt_optimize(opt.get(), &x, &fx);
  if (call.error) std::rethrow_exception(call.error);
  nlopt_check(r, "optimize");
  return {x, fx};
}

/// Global search for the maximum of f on [lo, hi] with NLopt GN_DIRECT_L (deterministic Lipschitzian
/// division of the interval; `maxeval` evaluations). Its best point seeds a local polish.
Maximum maximise_global(const std::function<double(double)>& f, double lo, double hi, int maxeval) {
  NloptHandle opt(nlopt_create(NLOPT_GN_DIRECT_L, 1));
  if (!opt) throw std::runtime_error("NLopt: cannot create a GN_DIRECT_L optimiser");
  NloptCall call{&f, opt.get(), nullptr};
  nlopt_check(nlopt_set_lower_bounds1(opt.get(), lo), "set_lower_bounds");
  nlopt_check(nlopt_set_upper_bounds1(opt.get(), hi), "set_upper_bounds");
  nlopt_check(nlopt_set_max_objective(opt.get(), nlopt_trampoline, &call), "set_max_objective");
  nlopt_check(nlopt_set_maxeval(opt.get(), maxeval), "set_maxeval");
  nlopt_check(nlopt_set_xtol_abs1(opt.get(), 1e-6 * (hi - lo)), "set_xtol_abs");
  double x = 0.5 * (lo + hi);
  double fx = 0.0;
  const nlopt_result r = nlopt_optimize(opt.get(), &x, &fx);
  if (call.error) std::rethrow_exception(call.error);
  nlopt_check(r, "optimize");
  return {x, fx};
}

// ---------------------------------------------------------------------------------------------------
// GSL root finding, wrapped the same way: abort handler off once, solver RAII-owned, statuses become
// exceptions, callback exceptions are stored (the callback returns NaN so GSL stops) and rethrown.

void gsl_handler_off_once() {
  static std::once_flag flag;
  std::call_once(flag, [] { gsl_set_error_handler_off(); });
}

struct GslSolverDeleter {
  void operator()(gsl_root_fsolver* s) const { gsl_root_fsolver_free(s); }
};

struct GslCall {
  const std::function<double(double)>* f;
  std::exception_ptr error;
};

double gsl_trampoline(double x, void* data) {
  auto* call = static_cast<GslCall*>(data);
  if (call->error) return std::nan("");
  try {
    return (*call->f)(x);
  } catch (...) {
    call->error = std::current_exception();
    return std::nan("");
  }
}

void gsl_status_check(int status, const char* what) {
  if (status != GSL_SUCCESS)
    throw std::runtime_error(std::string("GSL ") + what + ": " + gsl_strerror(status));
}

/// Root of f in [a, b] (f(a) and f(b) of opposite sign) by gsl_root_fsolver_brent to |Δx| ≤ xtol.
double brent_root(const std::function<double(double)>& f, double a, double b, double xtol) {
  gsl_handler_off_once();
  std::unique_ptr<gsl_root_fsolver, GslSolverDeleter> solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  if (!solver) throw std::runtime_error("GSL: cannot allocate a Brent root solver");
  GslCall call{&f, nullptr};
  gsl_function fn{&gsl_trampoline, &call};
  const int set = gsl_root_fsolver_set(solver.get(), &fn, std::min(a, b), std::max(a, b));
  if (call.error) std::rethrow_exception(call.error);
  gsl_status_check(set, "root_fsolver_set (band edge not bracketed)");
  for (int iter = 0; iter < 200; ++iter) {
    const int it = gsl_root_fsolver_iterate(solver.get());
    if (call.error) std::rethrow_exception(call.error);
    gsl_status_check(it, "root_fsolver_iterate");
    const double lo = gsl_root_fsolver_x_lower(solver.get());
    const double hi = gsl_root_fsolver_x_upper(solver.get());
    const int conv = gsl_root_test_interval(lo, hi, xtol, 0.0);
    if (conv == GSL_SUCCESS) return gsl_root_fsolver_root(solver.get());
    if (conv != GSL_CONTINUE) gsl_status_check(conv, "root_test_interval");
  }
  throw std::runtime_error("GSL Brent: no convergence in 200 iterations");
}

// ---------------------------------------------------------------------------------------------------

surrogate::Query query_at(const Conditions& c, double tau) {
  surrogate::Query q;
  q.mesh = c.mesh;
  q.concentration_kg_m2 = c.concentration_kg_m2;
  q.modulus_Pa = c.modulus_Pa;
  q.tau = tau;
  q.stress_Pa = c.stress_Pa;
  return q;
}

/// Collects extrapolation notes (each once) while evaluating.
struct Evaluator {
  const surrogate::Surrogate& s;
  const Conditions& c;
  const Options& o;
  double d_ave_m;
  std::vector<std::string> notes;

  double field(surrogate::Field f, const surrogate::Query& q, bool& extrapolated) {
    const surrogate::Value v = s.evaluate(f, q, o.allow_extrapolation);
    if (v.extrapolated) {
      extrapolated = true;
      if (std::find(notes.begin(), notes.end(), v.note) == notes.end()) notes.push_back(v.note);
    }
    return v.value;
  }

  /// K(τ) only (two interpolations): what the optimiser and the root finder call.
  double K(double tau) {
    const auto q = query_at(c, tau);
    bool ex = false;
    const double phi = field(surrogate::Field::porosity, q, ex);
    const double w = field(surrogate::Field::channel_aperture, q, ex);
    return model::evaluate(phi, w, d_ave_m, model::r_over_l_from_tau(tau)).K;
  }

  CurvePoint point(double tau) {
    using surrogate::Field;
    const auto q = query_at(c, tau);
    CurvePoint p{};
    p.tau = tau;
    p.porosity = field(Field::porosity, q, p.extrapolated);
    p.aperture_m = field(Field::channel_aperture, q, p.extrapolated);
    p.k = model::evaluate(p.porosity, p.aperture_m, d_ave_m, model::r_over_l_from_tau(tau));
    const double tensile = field(Field::tensile_failures, q, p.extrapolated);
    const double shear = field(Field::shear_failures, q, p.extrapolated);
    const double bonds = field(Field::initial_bonds, q, p.extrapolated);
    p.bond_failure_fraction = bonds > 0.0 ? (tensile + shear) / bonds : std::nan("");
    p.height_retention = field(Field::pillar_height, q, p.extrapolated) / initial_pillar_height_m;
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

std::string fmt_num(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

}  // namespace

CurvePoint evaluate_at(const surrogate::Surrogate& s, const Conditions& c, double tau, const Options& o) {
  check_conditions(c);
  const auto q = query_at(c, tau);
  Evaluator ev{s, c, o, s.d_ave_m(q), {}};
  return ev.point(tau);
}

Result design(const surrogate::Surrogate& s, const Conditions& c, const Options& o) {
  check_options(o);
  check_conditions(c);
  const auto& taus = s.table().axes.tau;
  if (taus.empty()) throw std::invalid_argument("design: the table has an empty tau axis");
  const double t0 = taus.front();
  const double t1 = taus.back();
  if (!(t0 > 0.0 && t1 < model::tau_max && t1 > t0)) {
    throw std::invalid_argument("design: the table's tau axis [" + fmt_num(t0) + ", " + fmt_num(t1) +
                                "] must lie inside (0, " + fmt_num(model::tau_max) +
                                ") and span an interval");
  }
  const double f = o.band_fraction;
  Evaluator ev{s, c, o, s.d_ave_m(query_at(c, t0)), {}};
  const std::function<double(double)> K = [&ev](double tau) { return ev.K(tau); };

  // Global stage: the table's τ nodes plus an even grid.
  std::vector<double> grid(taus.begin(), taus.end());
  for (int i = 0; i < o.samples; ++i) grid.push_back(t0 + (t1 - t0) * i / (o.samples - 1));
  std::sort(grid.begin(), grid.end());
  grid.erase(
      std::unique(grid.begin(), grid.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
      grid.end());
  Result r{};
  r.conditions = c;
  r.band_fraction = f;
  r.lambda = model::lambda_ratio(c.modulus_Pa, c.stress_Pa);
  r.curve.reserve(grid.size());
  for (double tau : grid) r.curve.push_back(ev.point(tau));
  const std::size_t n = r.curve.size();
  std::size_t best = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (r.curve[i].k.K > r.curve[best].k.K) best = i;
  }

  // Local stage: polish every grid maximum within 2 % of the best one.
  Maximum top{r.curve[best].tau, r.curve[best].k.K};
  for (std::size_t i = 0; i < n; ++i) {
    const double Ki = r.curve[i].k.K;
    const bool local_max = (i == 0 || Ki >= r.curve[i - 1].k.K) && (i + 1 == n || Ki >= r.curve[i + 1].k.K);
    if (!local_max || Ki < 0.98 * r.curve[best].k.K) continue;
    const double lo = r.curve[i == 0 ? 0 : i - 1].tau;
    const double hi = r.curve[i + 1 == n ? n - 1 : i + 1].tau;
    const Maximum m = maximise_local(K, lo, hi, r.curve[i].tau);
    if (m.f > top.f) top = m;
  }
  // NLopt global stage (DIRECT-L over the whole τ range), polished locally inside its grid interval:
  // catches a narrow peak that falls between grid points.
  const Maximum g0 = maximise_global(K, t0, t1, global_evaluations);
  if (g0.f > 0.98 * top.f) {
    const auto at = std::upper_bound(grid.begin(), grid.end(), g0.x);
    const std::size_t k = static_cast<std::size_t>(at - grid.begin());
    const double lo = grid[k == 0 ? 0 : k - 1];
    const double hi = grid[k >= n ? n - 1 : k];
    const Maximum m = maximise_local(K, std::min(lo, g0.x), std::max(hi, g0.x), g0.x);
    if (m.f > top.f) top = m;
    if (g0.f > top.f) top = g0;
  }
  r.tau_star = top.x;
  r.K_star_m3 = top.f;
  const double target = f * r.K_star_m3;
  const std::function<double(double)> g = [&ev, target](double tau) { return ev.K(tau) - target; };

  // Band: walk out from τ* to the first grid point below f K*, then Brent in that interval.
  const auto above = std::upper_bound(grid.begin(), grid.end(), r.tau_star);
  std::size_t j = static_cast<std::size_t>(above - grid.begin());  // first grid point > τ*
  while (j < n && r.curve[j].k.K >= target) ++j;
  if (j == n) {
    r.band_hi = t1;
    r.band_hi_at_table_edge = true;
  } else {
    const double a = (j == 0 || grid[j - 1] < r.tau_star) ? r.tau_star : grid[j - 1];
    r.band_hi = brent_root(g, a, grid[j], 1e-10);
  }
  std::ptrdiff_t i = static_cast<std::ptrdiff_t>(above - grid.begin()) - 1;  // last grid point ≤ τ*
  while (i >= 0 && r.curve[static_cast<std::size_t>(i)].k.K >= target) --i;
  if (i < 0) {
    r.band_lo = t0;
    r.band_lo_at_table_edge = true;
  } else {
    const auto iu = static_cast<std::size_t>(i);
    const double b = (iu + 1 >= n || grid[iu + 1] > r.tau_star) ? r.tau_star : grid[iu + 1];
    r.band_lo = brent_root(g, grid[iu], b, 1e-10);
  }

  r.tau_recommended = 0.5 * (r.tau_star + r.band_hi);
  r.recommendation_rule = recommendation_rule_text;
  if (r.band_hi_at_table_edge) r.recommendation_rule += "; the upper edge used is the table's tau limit";
  r.at_star = ev.point(r.tau_star);
  r.at_lo = ev.point(r.band_lo);
  r.at_hi = ev.point(r.band_hi);
  r.at_recommended = ev.point(r.tau_recommended);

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
  return r;
}

Result design_well(const surrogate::Surrogate& s, const wells::Well& w, const Options& o) {
  Conditions c{w.mesh, w.concentration_kg_m2.value_or(default_concentration_kg_m2), w.modulus_Pa,
               w.min_horizontal_stress_Pa};
  Result r = design(s, c, o);
  r.conventional = w.conventional();
  if (!w.concentration_kg_m2) {
    r.default_concentration = true;
    r.warnings.push_back("no proppant concentration given: using " + fmt_num(default_concentration_kg_m2) +
                         " kg/m^2 (the paper's base case)");
  }
  if (w.lambda_reported) {
    const double rel = std::abs(*w.lambda_reported - r.lambda) / r.lambda;
    if (rel > lambda_report_tolerance) {
      r.warnings.push_back("reported lambda " + fmt_num(*w.lambda_reported) + " differs from E/sigma = " +
                           fmt_num(r.lambda) + " by " + fmt_num(100.0 * rel, 3) + " % (> " +
                           fmt_num(100.0 * lambda_report_tolerance) + " %): check E and sigma units");
    }
  }
  if (!r.conventional) {
    r.tau_pumped = w.tau_pumped();
    if (r.tau_pumped) {
      r.pumped_in_band = *r.tau_pumped >= r.band_lo && *r.tau_pumped <= r.band_hi;
      const auto& taus = s.table().axes.tau;
      if (*r.tau_pumped >= taus.front() && *r.tau_pumped <= taus.back()) {
        r.at_pumped = evaluate_at(s, c, *r.tau_pumped, o);
      } else {
        r.notes.push_back("pumped tau " + fmt_num(*r.tau_pumped) + " lies outside the table's tau range [" +
                          fmt_num(taus.front()) + ", " + fmt_num(taus.back()) + "]");
      }
      if (w.tau_reported && std::abs(*w.tau_reported - *r.tau_pumped) > 0.01) {
        r.warnings.push_back("reported tau " + fmt_num(*w.tau_reported) +
                             " differs from t_p/t_f = " + fmt_num(*r.tau_pumped));
      }
      const double period = *w.t_p_s + *w.t_f_s;
      const double tr = r.tau_recommended;
      r.at_pumped_period = PulseTimes{tr * period / (1.0 + tr), period / (1.0 + tr), period};
    }
  }
  // Pulse schedule, Eqs. 2–4: needs Q, N, η, w0 and one of r / t_tot.
  std::vector<std::string> missing;
  if (!w.pump_rate_m3_per_s) missing.emplace_back("pump_rate_m3_min");
  if (!w.perforations) missing.emplace_back("perforations");
  if (!w.perforation_efficiency) missing.emplace_back("perforation_efficiency");
  if (!w.initial_aperture_m) missing.emplace_back("initial_aperture_mm");
  if (!w.pillar_radius_m && !w.pulse_period_s) missing.emplace_back("pillar_radius_mm or pulse_period_min");
  if (missing.empty()) {
    const model::PumpSetup pump{*w.pump_rate_m3_per_s, *w.perforations, *w.perforation_efficiency,
                                *w.initial_aperture_m};
    r.schedule = model::pulse_schedule(r.tau_recommended, pump, w.pillar_radius_m, w.pulse_period_s);
  } else {
    std::string m = "no pulse schedule (Eqs. 2-4): the well does not give ";
    for (std::size_t k = 0; k < missing.size(); ++k) m += (k ? ", " : "") + missing[k];
    r.notes.push_back(m);
  }
  return r;
}

}  // namespace chanfrac::design
