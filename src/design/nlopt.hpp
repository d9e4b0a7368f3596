#pragma once
// Internal to the design library: the one place that talks to NLopt (STYLE.md: RAII owner, one place
// mapping result codes to exceptions, callbacks that never let an exception cross NLopt's C frames).
#include <functional>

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

}  // namespace chanfrac::design::nlopt
