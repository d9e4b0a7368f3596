#pragma once
// Internal to the model library: the one place that talks to GSL (STYLE.md, wrapped the way NLopt's C++
// header wraps NLopt). No GSL header is included here; gsl.cpp owns them. What the wrapper guarantees:
//   * GSL's abort-on-error handler is switched off once per process (std::call_once) before any call;
//   * integration workspaces are RAII-owned;
//   * a GSL status other than GSL_SUCCESS becomes a gsl::Error in one function (check);
//   * an exception thrown by a user integrand never crosses GSL's C frames: it is caught, GSL is
//     stopped with a NaN and the exception is rethrown once GSL has returned.
#include <cstddef>
#include <functional>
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

}  // namespace chanfrac::model::gsl
