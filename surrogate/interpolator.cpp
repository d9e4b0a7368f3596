// Tensor-product Steffen interpolation over the response table, evaluated on local stencils.
//
// Along one axis, Steffen's cubic on [x_i, x_{i+1}] is fixed by y_i, y_{i+1} and the slopes there; the
// slope at an interior node uses its two neighbours, the end slopes are the end secants (GSL's
// gsl_interp_steffen convention). So nodes i−1..i+2 decide the value on that interval and a window of
// at most 4 nodes reproduces the full-axis interpolant (tests check this against GSL). The nested
// evaluation gathers the stencil's nodes (≤ 4 per axis, 1 where the query hits a node) into a small
// buffer and reduces it axis by axis from σ outwards, with no allocation.
#include "surrogate/interpolator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace chanfrac::surrogate {

namespace {

constexpr std::size_t n_axes = 5;
constexpr std::size_t max_window = 4;
constexpr std::size_t max_stencil = max_window * max_window * max_window * max_window * max_window;

/// Relative tolerance for "this coordinate is that node" (absorbs rounding in λ·σ or unit conversions).
constexpr double snap_rel = 1e-12;

/// Display of one axis in messages: name, unit and the factor from SI to that unit.
struct AxisDisplay {
  const char* name;
  const char* unit;
  double per_si;
};
constexpr std::array<AxisDisplay, n_axes> display{{
    {"mesh d_ave", "mm", 1e3},
    {"concentration", "kg/m^2", 1.0},
    {"modulus E", "GPa", 1e-9},
    {"tau", "", 1.0},
    {"stress", "MPa", 1e-6},
}};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string shown(std::size_t axis, double v_si) {
  const AxisDisplay& d = display[axis];
  return num(v_si * d.per_si) + (d.unit[0] ? std::string(" ") + d.unit : std::string());
}

std::string range_text(std::size_t axis, const std::vector<double>& x) {
  std::string s = "[";  // built by appending: GCC 12 -Wrestrict misfires on "lit" + std::string&&
  s += shown(axis, x.front());
  s += ", ";
  s += shown(axis, x.back());
  s += "]";
  return s;
}

/// Steffen (1990) slope at an interior node from the secants and spacings on either side.
inline double steffen_slope(double h_left, double h_right, double s_left, double s_right) {
  if (s_left * s_right <= 0.0) return 0.0;
  const double p = (s_left * h_right + s_right * h_left) / (h_left + h_right);
  const double m = std::min({std::fabs(s_left), std::fabs(s_right), 0.5 * std::fabs(p)});
  return std::copysign(2.0 * m, s_left);
}

/// The interpolant on one axis window: nodes x[0..n), values y[0..n), the query lying in
/// [x[k], x[k+1]] (k = interval index within the window). n = 2 is linear; n ≥ 3 is Steffen's cubic,
/// the slope at a window end being the end secant (which equals the full axis's rule, see file comment).
inline double eval_window(const double* x, const double* y, std::size_t n, std::size_t k, double xq) {
  const double h = x[k + 1] - x[k];
  const double s = (y[k + 1] - y[k]) / h;
  const double t = xq - x[k];
  if (n == 2) return y[k] + s * t;
  const double d0 =
      (k == 0) ? s : steffen_slope(x[k] - x[k - 1], h, (y[k] - y[k - 1]) / (x[k] - x[k - 1]), s);
  const double d1 =
      (k + 2 >= n) ? s
                   : steffen_slope(h, x[k + 2] - x[k + 1], s, (y[k + 2] - y[k + 1]) / (x[k + 2] - x[k + 1]));
  const double b = (3.0 * s - 2.0 * d0 - d1) / h;
  const double a = (d0 + d1 - 2.0 * s) / (h * h);
  return y[k] + t * (d0 + t * (b + t * a));
}

/// Where a query sits on one axis: the window [first, first + count) of node indices, and, if it is
/// not a node, the interval index within the window and the coordinate.
struct AxisStencil {
  std::size_t first = 0;
  std::size_t count = 1;     ///< 1 ⇒ exactly node `first`
  std::size_t interval = 0;  ///< within the window, when count > 1
  double x = 0.0;
};

/// Place coordinate v on axis `axis` with nodes xs; clamps (and notes) or throws when outside.
/// `what` names the coordinate in messages; `lambda`, if not NaN, says E came from λ·σ.
AxisStencil place(std::size_t axis, const std::vector<double>& xs, double v, bool allow_extrapolation,
                  const char* what, Value& out, double lambda = std::numeric_limits<double>::quiet_NaN()) {
  const std::size_t n = xs.size();
  const double tol = snap_rel * std::max(std::fabs(xs.front()), std::fabs(xs.back()));
  const double lo = xs.front();
  const double hi = xs.back();
  if (v < lo - tol || v > hi + tol) {
    std::string where = what;
    if (!std::isnan(lambda)) where += " = lambda*sigma (lambda " + num(lambda) + ")";
    where += " = " + shown(axis, v) + " is outside the table's " + display[axis].name + " range " +
             range_text(axis, xs);
    if (!allow_extrapolation) throw OutOfTable(where);
    out.extrapolated = true;
    out.note += (out.note.empty() ? "" : "; ") + where + ", clamped to " + shown(axis, v < lo ? lo : hi);
    v = v < lo ? lo : hi;
  }
  v = std::clamp(v, lo, hi);
  // Snap to a node within tolerance (the node itself: exact at nodes).
  const auto it = std::lower_bound(xs.begin(), xs.end(), v - tol);
  if (it != xs.end() && std::fabs(*it - v) <= tol) {
    return AxisStencil{
        .first = static_cast<std::size_t>(it - xs.begin()), .count = 1, .interval = 0, .x = *it};
  }
  // Here n ≥ 2 and lo < v < hi: interval i with xs[i] < v < xs[i+1].
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), v) - xs.begin()) - 1;
  if (n == 2) return AxisStencil{.first = 0, .count = 2, .interval = 0, .x = v};
  const std::size_t first = (i == 0) ? 0 : i - 1;
  const std::size_t last = std::min(n - 1, i + 2);
  return AxisStencil{.first = first, .count = last - first + 1, .interval = i - first, .x = v};
}

}  // namespace

Surrogate::Surrogate(Table table) : table_(std::move(table)) {
  validate(table_);
  mesh_d_ave_.reserve(table_.axes.mesh.size());
  for (const Mesh& m : table_.axes.mesh) mesh_d_ave_.push_back(m.d_ave_m);
}

double Surrogate::d_ave_m(const Query& q) const {
  if (const auto* label = std::get_if<std::string>(&q.mesh)) {
    for (const Mesh& m : table_.axes.mesh) {
      if (m.label == *label) return m.d_ave_m;
    }
    std::string labels;
    for (const Mesh& m : table_.axes.mesh) labels += (labels.empty() ? "" : ", ") + m.label;
    throw OutOfTable("mesh '" + *label + "' is not in the table (meshes: " + labels + ")");
  }
  return std::get<double>(q.mesh);
}

Value Surrogate::evaluate(Field f, const Query& q, bool allow_extrapolation) const {
  const Axes& ax = table_.axes;
  if (q.modulus_Pa.has_value() == q.lambda.has_value()) {
    throw std::invalid_argument("surrogate query: give exactly one of modulus_Pa and lambda (E/sigma)");
  }
  Value out{.value = 0.0, .extrapolated = false, .note = {}};

  std::array<AxisStencil, n_axes> st;
  // Mesh: a label is a node; a number is a d_ave to interpolate at.
  if (const auto* label = std::get_if<std::string>(&q.mesh)) {
    const auto it =
        std::find_if(ax.mesh.begin(), ax.mesh.end(), [&](const Mesh& m) { return m.label == *label; });
    if (it == ax.mesh.end()) (void)d_ave_m(q);  // throws OutOfTable listing the meshes
    st[0] = AxisStencil{
        .first = static_cast<std::size_t>(it - ax.mesh.begin()), .count = 1, .interval = 0, .x = 0};
  } else {
    const double d = std::get<double>(q.mesh);
    if (!std::isfinite(d) || d <= 0.0) {
      throw std::invalid_argument("surrogate query: mesh d_ave must be a positive length in m, got " +
                                  num(d));
    }
    st[0] = place(0, mesh_d_ave_, d, allow_extrapolation, "mesh d_ave", out);
  }
  const auto finite = [](double v, const char* name) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("surrogate query: ") + name + " is not finite");
  };
  finite(q.concentration_kg_m2, "concentration_kg_m2");
  finite(q.tau, "tau");
  finite(q.stress_Pa, "stress_Pa");
  st[1] = place(1, ax.concentration_kg_m2, q.concentration_kg_m2, allow_extrapolation, "concentration", out);
  // With λ given, E = λ·σ uses the queried σ (the well's real modulus), even if σ itself gets clamped.
  st[4] = place(4, ax.stress_Pa, q.stress_Pa, allow_extrapolation, "stress", out);
  st[3] = place(3, ax.tau, q.tau, allow_extrapolation, "tau", out);
  if (q.modulus_Pa) {
    finite(*q.modulus_Pa, "modulus_Pa");
    st[2] = place(2, ax.modulus_Pa, *q.modulus_Pa, allow_extrapolation, "modulus E", out);
  } else {
    finite(*q.lambda, "lambda");
    st[2] =
        place(2, ax.modulus_Pa, *q.lambda * q.stress_Pa, allow_extrapolation, "modulus E", out, *q.lambda);
  }

  // Gather the stencil's node values (row-major over the five windows), checking the mask.
  const std::vector<double>& data = table_.values[static_cast<std::size_t>(f)];
  std::array<double, max_stencil> buf;
  std::size_t k = 0;
  for (std::size_t a0 = 0; a0 < st[0].count; ++a0)
    for (std::size_t a1 = 0; a1 < st[1].count; ++a1)
      for (std::size_t a2 = 0; a2 < st[2].count; ++a2)
        for (std::size_t a3 = 0; a3 < st[3].count; ++a3) {
          const std::size_t base =
              ax.index(st[0].first + a0, st[1].first + a1, st[2].first + a2, st[3].first + a3, 0);
          for (std::size_t a4 = 0; a4 < st[4].count; ++a4) {
            const std::size_t node = base + st[4].first + a4;
            if (!table_.valid[node]) {
              const std::size_t im = st[0].first + a0, ic = st[1].first + a1, ie = st[2].first + a2,
                                it = st[3].first + a3, is = st[4].first + a4;
              throw OutOfTable("the interpolation stencil needs table node (mesh " + ax.mesh[im].label +
                               ", c " + shown(1, ax.concentration_kg_m2[ic]) + ", E " +
                               shown(2, ax.modulus_Pa[ie]) + ", tau " + shown(3, ax.tau[it]) + ", stress " +
                               shown(4, ax.stress_Pa[is]) + "), which holds no valid DEM result");
            }
            buf[k++] = data[node];
          }
        }

  // Reduce axis by axis, innermost (σ) first; each step collapses the last window in place.
  const std::array<const std::vector<double>*, n_axes> coords{&mesh_d_ave_, &ax.concentration_kg_m2,
                                                              &ax.modulus_Pa, &ax.tau, &ax.stress_Pa};
  std::size_t outer = k;
  for (std::size_t axis = n_axes; axis-- > 0;) {
    const AxisStencil& s = st[axis];
    if (s.count == 1) continue;
    outer /= s.count;
    const double* x = coords[axis]->data() + s.first;
    for (std::size_t o = 0; o < outer; ++o) {
      buf[o] = eval_window(x, &buf[o * s.count], s.count, s.interval, s.x);
    }
  }
  out.value = buf[0];
  return out;
}

}  // namespace chanfrac::surrogate
