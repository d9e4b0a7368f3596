// NLopt wrapper of the design library (see nlopt.hpp).
#include "design/nlopt.hpp"

#include <nlopt.h>

#include <algorithm>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace chanfrac::design::nlopt {

namespace {

// The handle is owned by a unique_ptr; the objective is a std::function called through a C trampoline
// that stores an exception, tells NLopt to stop, and lets the caller rethrow once nlopt_optimize returned.
struct Deleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using Handle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, Deleter>;

struct Call {
  const std::function<double(double)>* f;
  nlopt_opt opt;
  std::exception_ptr error;
};

double trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto* call = static_cast<Call*>(data);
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

void check(nlopt_result r, const char* what) {
  if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED && r != NLOPT_FORCED_STOP) {
    throw std::runtime_error(std::string("NLopt ") + what + " failed: " + nlopt_result_to_string(r));
  }
}

Handle make(nlopt_algorithm a, const char* name, double lo, double hi) {
  Handle opt(nlopt_create(a, 1));
  if (!opt) throw std::runtime_error(std::string("NLopt: cannot create an ") + name + " optimiser");
  check(nlopt_set_lower_bounds1(opt.get(), lo), "set_lower_bounds");
  check(nlopt_set_upper_bounds1(opt.get(), hi), "set_upper_bounds");
  return opt;
}

Maximum run(const Handle& opt, Call& call, double x0) {
  check(nlopt_set_max_objective(opt.get(), trampoline, &call), "set_max_objective");
  double x = x0;
  double fx = 0.0;
  const nlopt_result r = nlopt_optimize(opt.get(), &x, &fx);
  if (call.error) std::rethrow_exception(call.error);
  check(r, "optimize");
  return {x, fx};
}

struct CallN {
  const std::function<double(const std::vector<double>&)>* f;
  nlopt_opt opt;
  std::exception_ptr error;
  std::vector<double> x;
  int evaluations = 0;
};

double trampoline_n(unsigned n, const double* x, double* grad, void* data) {
  auto* call = static_cast<CallN*>(data);
  (void)grad;  // derivative-free algorithms only
  try {
    call->x.assign(x, x + n);
    ++call->evaluations;
    return (*call->f)(call->x);
  } catch (...) {
    call->error = std::current_exception();
    nlopt_force_stop(call->opt);
    return 0.0;
  }
}

}  // namespace

MinimumN minimise_bounded(const std::function<double(const std::vector<double>&)>& f,
                          const std::vector<double>& lo, const std::vector<double>& hi,
                          const std::vector<double>& x0, double xtol_abs, int maxeval) {
  const std::size_t n = lo.size();
  if (n == 0 || hi.size() != n || x0.size() != n)
    throw std::invalid_argument("minimise_bounded: lo, hi and x0 need the same length >= 1");
  std::vector<double> step(n);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(hi[i] > lo[i])) throw std::invalid_argument("minimise_bounded: every hi must exceed its lo");
    step[i] = 0.25 * (hi[i] - lo[i]);
    x[i] = std::clamp(x0[i], lo[i], hi[i]);
  }
  Handle opt(nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(n)));
  if (!opt) throw std::runtime_error("NLopt: cannot create an LN_BOBYQA optimiser");
  CallN call{&f, opt.get(), nullptr, {}, 0};
  check(nlopt_set_lower_bounds(opt.get(), lo.data()), "set_lower_bounds");
  check(nlopt_set_upper_bounds(opt.get(), hi.data()), "set_upper_bounds");
  check(nlopt_set_xtol_abs1(opt.get(), xtol_abs), "set_xtol_abs");
  check(nlopt_set_maxeval(opt.get(), maxeval), "set_maxeval");
  check(nlopt_set_initial_step(opt.get(), step.data()), "set_initial_step");
  check(nlopt_set_min_objective(opt.get(), trampoline_n, &call), "set_min_objective");
  double fx = 0.0;
  const nlopt_result r = nlopt_optimize(opt.get(), x.data(), &fx);
  if (call.error) std::rethrow_exception(call.error);
  check(r, "optimize");
  return {x, fx, call.evaluations};
}

Maximum maximise_local(const std::function<double(double)>& f, double lo, double hi, double x0) {
  const Handle opt = make(NLOPT_LN_BOBYQA, "LN_BOBYQA", lo, hi);
  Call call{&f, opt.get(), nullptr};
  check(nlopt_set_xtol_abs1(opt.get(), 1e-9), "set_xtol_abs");
  check(nlopt_set_maxeval(opt.get(), 200), "set_maxeval");
  const double step = 0.25 * (hi - lo);
  check(nlopt_set_initial_step(opt.get(), &step), "set_initial_step");
  return run(opt, call, std::clamp(x0, lo, hi));
}

Maximum maximise_global(const std::function<double(double)>& f, double lo, double hi, int maxeval) {
  const Handle opt = make(NLOPT_GN_DIRECT_L, "GN_DIRECT_L", lo, hi);
  Call call{&f, opt.get(), nullptr};
  check(nlopt_set_maxeval(opt.get(), maxeval), "set_maxeval");
  check(nlopt_set_xtol_abs1(opt.get(), 1e-6 * (hi - lo)), "set_xtol_abs");
  return run(opt, call, 0.5 * (lo + hi));
}

}  // namespace chanfrac::design::nlopt
