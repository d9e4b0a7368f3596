#pragma once
// The one place that talks to NLopt (STYLE.md: RAII owner, one place mapping result codes to exceptions,
// callbacks that never let an exception cross NLopt's C frames): the design library's τ search, and the
// bounded fit of the proppant calibration (src/calibration/calibrate_proppant.cpp).
#include <functional>
#include <vector>

namespace chanfrac::design::nlopt {

struct Maximum {
  double x;
  double f;
};

/// Maximise f on [lo, hi] from x0 with NLopt LN_BOBYQA (derivative-free, bounded; x tolerance 1e-9,
/// at most 200 evaluations). Rethrows whatever f throws; throws std::runtime_error if NLopt fails.
Maximum maximise_local(const std::function<double(double)>& f, double lo, double hi, double x0);

/// Global maximum of f on [lo, hi] by NLopt GN_DIRECT_L (deterministic Lipschitzian division of the
/// interval; `maxeval` evaluations, x tolerance 1e-6 (hi − lo)).
Maximum maximise_global(const std::function<double(double)>& f, double lo, double hi, int maxeval);

struct MinimumN {
  std::vector<double> x;
  double f;
  int evaluations;
};

/// Minimise f over the box [lo, hi] (same length n ≥ 1) from x0 with NLopt LN_BOBYQA (derivative-free,
/// bounded), initial step 0.25 (hi − lo) per coordinate, stopping when a step changes every coordinate by
/// less than `xtol_abs` or
/// after `maxeval` evaluations. Rethrows whatever f throws; throws std::invalid_argument for mismatched
/// lengths or an empty box, std::runtime_error if NLopt fails.
MinimumN minimise_bounded(const std::function<double(const std::vector<double>&)>& f,
                          const std::vector<double>& lo, const std::vector<double>& hi,
                          const std::vector<double>& x0, double xtol_abs, int maxeval);

}  // namespace chanfrac::design::nlopt
