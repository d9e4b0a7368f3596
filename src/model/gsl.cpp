// GSL wrapper of the model library (see gsl.hpp for the guarantees).
#include "model/gsl.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_qrng.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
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

namespace {

struct RootSolverDeleter {
  void operator()(gsl_root_fsolver* s) const noexcept { gsl_root_fsolver_free(s); }
};

/// Rethrows what the callback stored, then maps a non-finite value and the status.
void finish(const Closure& c, int status, const char* routine) {
  if (c.error) std::rethrow_exception(c.error);
  if (c.non_finite)
    throw Error(GSL_EBADFUNC, std::string(routine) + ": function returned a non-finite value");
  check(status, routine);
}

}  // namespace

double brent_root(const std::function<double(double)>& f, double a, double b, double xtol) {
  disable_abort_handler();
  std::unique_ptr<gsl_root_fsolver, RootSolverDeleter> solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  if (!solver) throw std::bad_alloc();
  Closure closure{&f, nullptr, false};
  gsl_function gf{&trampoline, &closure};
  finish(closure, gsl_root_fsolver_set(solver.get(), &gf, std::min(a, b), std::max(a, b)),
         "gsl_root_fsolver_set (root not bracketed?)");
  for (int iter = 0; iter < 200; ++iter) {
    finish(closure, gsl_root_fsolver_iterate(solver.get()), "gsl_root_fsolver_iterate");
    const double lo = gsl_root_fsolver_x_lower(solver.get());
    const double hi = gsl_root_fsolver_x_upper(solver.get());
    const int conv = gsl_root_test_interval(lo, hi, xtol, 0.0);
    if (conv == GSL_SUCCESS) return gsl_root_fsolver_root(solver.get());
    if (conv != GSL_CONTINUE) check(conv, "gsl_root_test_interval");
  }
  throw Error(GSL_EMAXITER, "gsl_root_fsolver_brent: no convergence in 200 iterations");
}

struct SobolSequence::Impl {
  struct Deleter {
    void operator()(gsl_qrng* q) const noexcept { gsl_qrng_free(q); }
  };
  std::unique_ptr<gsl_qrng, Deleter> q;
};

SobolSequence::SobolSequence(std::size_t dims) : impl_(std::make_unique<Impl>()), dims_(dims) {
  disable_abort_handler();
  if (dims < 1 || dims > 40) {
    throw Error(GSL_EINVAL, "gsl_qrng_sobol: " + std::to_string(dims) + " dimensions, allowed 1-40");
  }
  impl_->q.reset(gsl_qrng_alloc(gsl_qrng_sobol, static_cast<unsigned>(dims)));
  if (!impl_->q) throw std::bad_alloc();
}

SobolSequence::~SobolSequence() = default;

void SobolSequence::next(double* point) { check(gsl_qrng_get(impl_->q.get(), point), "gsl_qrng_get"); }

}  // namespace chanfrac::model::gsl
