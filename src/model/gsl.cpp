// GSL wrapper of the model library (see gsl.hpp for the guarantees).
#include "model/gsl.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <new>

namespace chanfrac::model::gsl {

void disable_abort_handler() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

void check(int status, const char* routine) {
  if (status == GSL_SUCCESS) return;
  throw Error(status, std::string(routine) + " failed: " + gsl_strerror(status) + " (GSL status " +
                          std::to_string(status) + ")");
}

namespace {

struct WorkspaceDeleter {
  void operator()(gsl_integration_workspace* w) const noexcept { gsl_integration_workspace_free(w); }
};
using Workspace = std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter>;

Workspace make_workspace(std::size_t intervals) {
  Workspace w(gsl_integration_workspace_alloc(intervals));
  if (!w) throw std::bad_alloc();
  return w;
}

/// What GSL's C callback sees: the integrand and a slot for an exception it threw.
struct Closure {
  const std::function<double(double)>* f;
  std::exception_ptr error;
  bool non_finite = false;
};

double trampoline(double x, void* params) noexcept {
  auto* c = static_cast<Closure*>(params);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (c->error) return nan;
  try {
    const double v = (*c->f)(x);
    if (!std::isfinite(v)) c->non_finite = true;
    return v;
  } catch (...) {
    c->error = std::current_exception();
    return nan;
  }
}

}  // namespace

Integral integrate_qags(const std::function<double(double)>& f, double a, double b,
                        const QuadratureTolerance& tol) {
  disable_abort_handler();
  Workspace w = make_workspace(tol.max_intervals);
  Closure closure{&f, nullptr, false};
  gsl_function gf{&trampoline, &closure};
  double value = 0.0;
  double abs_error = 0.0;
  const int status =
      gsl_integration_qags(&gf, a, b, tol.abs, tol.rel, tol.max_intervals, w.get(), &value, &abs_error);
  if (closure.error) std::rethrow_exception(closure.error);
  if (closure.non_finite)
    throw Error(GSL_EBADFUNC, "gsl_integration_qags: integrand returned a non-finite value");
  check(status, "gsl_integration_qags");
  return {value, abs_error, w->size};
}

}  // namespace chanfrac::model::gsl
