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

namespace {

/// The grid an evaluation runs on: the main table or its conventional reference.
struct Grid {
  const Axes& axes;
  const std::vector<unsigned char>& valid;
  const std::vector<unsigned char>& closed;  ///< may be empty (nothing closed)
  const std::vector<double>& mesh_d_ave;
  bool is_closed(std::size_t flat) const { return !closed.empty() && closed[flat] != 0; }
};

using Stencil = std::array<AxisStencil, n_axes>;

/// Per axis the node indices of the query's cell: [lo, hi] (lo = hi when the query sits on a node).
std::array<std::array<std::size_t, 2>, n_axes> cell_of(const Stencil& st) {
  std::array<std::array<std::size_t, 2>, n_axes> c{};
  for (std::size_t a = 0; a < n_axes; ++a) {
    const std::size_t lo = st[a].first + (st[a].count == 1 ? 0 : st[a].interval);
    c[a] = {lo, st[a].count == 1 ? lo : lo + 1};
  }
  return c;
}

/// Calls fn(flat, idx) for every node of the stencil in row-major order.
template <class Fn>
void for_stencil(const Axes& ax, const Stencil& st, Fn&& fn) {
  std::array<std::size_t, n_axes> i{};
  for (std::size_t a0 = 0; a0 < st[0].count; ++a0)
    for (std::size_t a1 = 0; a1 < st[1].count; ++a1)
      for (std::size_t a2 = 0; a2 < st[2].count; ++a2)
        for (std::size_t a3 = 0; a3 < st[3].count; ++a3)
          for (std::size_t a4 = 0; a4 < st[4].count; ++a4) {
            i = {st[0].first + a0, st[1].first + a1, st[2].first + a2, st[3].first + a3, st[4].first + a4};
            fn(ax.index(i[0], i[1], i[2], i[3], i[4]), i);
          }
}

bool cell_has_closed(const Grid& g, const Stencil& st) {
  const auto c = cell_of(st);
  bool closed = false;
  for_stencil(g.axes, st, [&](std::size_t flat, const std::array<std::size_t, n_axes>& i) {
    for (std::size_t a = 0; a < n_axes; ++a)
      if (i[a] < c[a][0] || i[a] > c[a][1]) return;
    closed = closed || g.is_closed(flat);
  });
  return closed;
}

/// Shorten the windows so no closed node outside an all-open cell is read (docs/formats.md "Node
/// states"): a closed neighbour's axis loses that end of its window (Steffen's end-secant rule there).
void drop_closed_neighbours(const Grid& g, Stencil& st) {
  for (bool changed = true; changed;) {
    changed = false;
    const auto c = cell_of(st);
    std::array<std::size_t, n_axes> hit{};
    bool found = false;
    for_stencil(g.axes, st, [&](std::size_t flat, const std::array<std::size_t, n_axes>& i) {
      if (!found && g.is_closed(flat)) {
        hit = i;
        found = true;
      }
    });
    if (!found) return;
    for (std::size_t a = 0; a < n_axes && !changed; ++a) {
      if (hit[a] < c[a][0]) {  // the window's first node
        ++st[a].first;
        --st[a].count;
        --st[a].interval;
        changed = true;
      } else if (hit[a] > c[a][1]) {  // the window's last node
        --st[a].count;
        changed = true;
      }
    }
  }
}

[[noreturn]] void hole(const Axes& ax, const std::array<std::size_t, n_axes>& i) {
  throw OutOfTable("the interpolation stencil needs table node (mesh " + ax.mesh[i[0]].label + ", c " +
                   shown(1, ax.concentration_kg_m2[i[1]]) + ", E " + shown(2, ax.modulus_Pa[i[2]]) +
                   ", tau " + shown(3, ax.tau[i[3]]) + ", stress " + shown(4, ax.stress_Pa[i[4]]) +
                   "), which holds no valid DEM result");
}

/// Steffen reduction of the gathered node values, axis by axis from σ outwards.
double reduce(const Grid& g, const Stencil& st, std::array<double, max_stencil>& buf, std::size_t k) {
  const std::array<const std::vector<double>*, n_axes> coords{
      &g.mesh_d_ave, &g.axes.concentration_kg_m2, &g.axes.modulus_Pa, &g.axes.tau, &g.axes.stress_Pa};
  std::size_t outer = k;
  for (std::size_t axis = n_axes; axis-- > 0;) {
    const AxisStencil& s = st[axis];
    if (s.count == 1) continue;
    outer /= s.count;
    const double* x = coords[axis]->data() + s.first;
    for (std::size_t o = 0; o < outer; ++o)
      buf[o] = eval_window(x, &buf[o * s.count], s.count, s.interval, s.x);
  }
  return buf[0];
}

/// Where the query lies on every axis (clamped and noted, or OutOfTable).
Stencil place_query(const Grid& g, const Query& q, bool allow_extrapolation, Value& out) {
  const Axes& ax = g.axes;
  if (q.modulus_Pa.has_value() == q.lambda.has_value()) {
    throw std::invalid_argument("surrogate query: give exactly one of modulus_Pa and lambda (E/sigma)");
  }
  Stencil st;
  // Mesh: a label is a node; a number is a d_ave to interpolate at.
  if (const auto* label = std::get_if<std::string>(&q.mesh)) {
    const auto it =
        std::find_if(ax.mesh.begin(), ax.mesh.end(), [&](const Mesh& m) { return m.label == *label; });
    st[0] = AxisStencil{
        .first = static_cast<std::size_t>(it - ax.mesh.begin()), .count = 1, .interval = 0, .x = 0};
  } else {
    const double d = std::get<double>(q.mesh);
    if (!std::isfinite(d) || d <= 0.0) {
      throw std::invalid_argument("surrogate query: mesh d_ave must be a positive length in m, got " +
                                  num(d));
    }
    st[0] = place(0, g.mesh_d_ave, d, allow_extrapolation, "mesh d_ave", out);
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
  return st;
}

/// A field on a grid (docs/formats.md "Node states"): NaN with closed_cell set when the cell has a closed
/// corner, else Steffen over the stencil without closed neighbours; OutOfTable at a hole.
Value field_on(const Grid& g, const std::vector<double>& data, const Query& q, bool allow_extrapolation) {
  Value out{.value = 0.0, .extrapolated = false, .note = {}};
  Stencil st = place_query(g, q, allow_extrapolation, out);
  if (cell_has_closed(g, st)) {
    out.closed_cell = true;
    out.value = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  drop_closed_neighbours(g, st);
  std::array<double, max_stencil> buf;
  std::size_t k = 0;
  for_stencil(g.axes, st, [&](std::size_t flat, const std::array<std::size_t, n_axes>& i) {
    if (!g.valid[flat]) hole(g.axes, i);
    buf[k++] = data[flat];
  });
  out.value = reduce(g, st, buf, k);
  return out;
}

/// Node values from `fn` (closed nodes included) interpolated over the full stencil; OutOfTable at a hole.
Value nodes_on(const Grid& g, const Query& q, const Surrogate::NodeValue& fn, bool allow_extrapolation) {
  Value out{.value = 0.0, .extrapolated = false, .note = {}};
  const Stencil st = place_query(g, q, allow_extrapolation, out);
  out.closed_cell = cell_has_closed(g, st);
  std::array<double, max_stencil> buf;
  std::size_t k = 0;
  for_stencil(g.axes, st, [&](std::size_t flat, const std::array<std::size_t, n_axes>& i) {
    const bool closed = g.is_closed(flat);
    if (!g.valid[flat] && !closed) hole(g.axes, i);
    buf[k++] = fn(NodeRef{.index = i, .flat = flat, .closed = closed});
  });
  out.value = reduce(g, st, buf, k);
  return out;
}

}  // namespace

Value Surrogate::evaluate(Field f, const Query& q, bool allow_extrapolation) const {
  check_mesh(q);
  return field_on(Grid{table_.axes, table_.valid, table_.closed, mesh_d_ave_},
                  table_.values[static_cast<std::size_t>(f)], q, allow_extrapolation);
}

Value Surrogate::evaluate_nodes(const Query& q, const NodeValue& value, bool allow_extrapolation) const {
  check_mesh(q);
  return nodes_on(Grid{table_.axes, table_.valid, table_.closed, mesh_d_ave_}, q, value, allow_extrapolation);
}

Value Surrogate::evaluate_conventional(ConventionalField f, const Query& q, bool allow_extrapolation) const {
  const ConventionalGrid& c = conventional_grid();
  check_mesh(q);
  return field_on(Grid{c.axes, c.valid, c.closed, mesh_d_ave_},
                  f == ConventionalField::porosity ? c.porosity : c.thickness, q, allow_extrapolation);
}

Value Surrogate::evaluate_conventional_nodes(const Query& q, const NodeValue& value,
                                             bool allow_extrapolation) const {
  const ConventionalGrid& c = conventional_grid();
  check_mesh(q);
  return nodes_on(Grid{c.axes, c.valid, c.closed, mesh_d_ave_}, q, value, allow_extrapolation);
}

const ConventionalGrid& Surrogate::conventional_grid() const {
  if (!table_.conventional)
    throw OutOfTable("the table holds no conventional reference (schema 3 /conventional)");
  return *table_.conventional;
}

void Surrogate::check_mesh(const Query& q) const {
  if (std::holds_alternative<std::string>(q.mesh)) (void)d_ave_m(q);  // throws OutOfTable listing the meshes
}

}  // namespace chanfrac::surrogate
