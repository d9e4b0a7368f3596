#pragma once
// The one place that talks to GSL (STYLE.md, wrapped the way NLopt's C++ header wraps NLopt), used by
// model, design, report and surrogate-free callers alike. No GSL header is included here; gsl.cpp owns
// them. One error policy, whatever the routine:
//   * GSL's abort-on-error handler is switched off once per process (std::call_once) before any call,
//     and never switched back;
//   * workspaces, solvers and generators are RAII-owned;
//   * a GSL status other than GSL_SUCCESS becomes a gsl::Error in one function (check);
//   * an exception thrown by a user integrand never crosses GSL's C frames: it is caught, GSL is
//     stopped with a NaN and the exception is rethrown once GSL has returned.
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace chanfrac::model::gsl {

/// A GSL routine reported failure. status() is the GSL error code (gsl_errno.h, e.g. GSL_EROUND = 18).
class Error : public std::runtime_error {
 public:
  Error(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const noexcept { return status_; }

 private:
  int status_;
};

/// Switch GSL's default error handler (which aborts) off; idempotent and thread-safe.
void disable_abort_handler();

/// Throws Error unless status == GSL_SUCCESS; the message names the routine and GSL's reason.
void check(int status, const char* routine);

struct QuadratureTolerance {
  double abs = 0.0;                  ///< absolute error target
  double rel = 1e-12;                ///< relative error target; GSL stops at max(abs, rel·|I|)
  std::size_t max_intervals = 2000;  ///< size of the integration workspace
};

struct Integral {
  double value;
  double abs_error;       ///< GSL's error estimate
  std::size_t intervals;  ///< subintervals used
};

/// ∫_a^b f(x) dx by GSL QAGS: adaptive 21-point Gauss–Kronrod with Wynn-ε extrapolation, which also
/// copes with integrable endpoint singularities. Throws Error if GSL cannot meet the tolerance or the
/// integrand returns a non-finite value; rethrows whatever f throws.
Integral integrate_qags(const std::function<double(double)>& f, double a, double b,
                        const QuadratureTolerance& tol = {});

/// Root of f in [a, b] (f(a), f(b) of opposite sign) by gsl_root_fsolver_brent, to an interval of width
/// ≤ xtol (at most 200 iterations). Throws Error if the root is not bracketed or the solver fails or does
/// not converge, Error(GSL_EBADFUNC) if f returns a non-finite value; rethrows whatever f throws.
double brent_root(const std::function<double(double)>& f, double a, double b, double xtol);

/// A `dims`-dimensional Sobol quasi-random sequence (gsl_qrng_sobol, 1 ≤ dims ≤ 40), RAII-owned.
class SobolSequence {
 public:
  explicit SobolSequence(std::size_t dims);
  ~SobolSequence();
  SobolSequence(const SobolSequence&) = delete;
  SobolSequence& operator=(const SobolSequence&) = delete;
  std::size_t dims() const { return dims_; }
  /// The next point, each coordinate in [0, 1); `point` must hold dims() values.
  void next(double* point);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t dims_;
};

}  // namespace chanfrac::model::gsl
