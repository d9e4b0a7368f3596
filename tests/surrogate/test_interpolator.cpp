// Surrogate interpolation: exact at nodes, agreement with GSL's full-axis Steffen spline (the 4-node
// window is exact), nested tensor product, no overshoot, continuity, multilinear reproduction, refusal
// and marking outside the table, the validity mask, label/d_ave and E/λ queries, and a timing message.
#include <doctest/doctest.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "support/synthetic_table.hpp"
#include "surrogate/interpolator.hpp"

using namespace chanfrac::surrogate;
using chanfrac::testing::make_synthetic_table;

namespace {

/// GSL's Steffen spline over a whole axis: the reference the windowed evaluation must match.
class GslSteffen {
 public:
  GslSteffen(std::vector<double> x, std::vector<double> y)
      : x_(std::move(x)),
        y_(std::move(y)),
        interp_(gsl_interp_alloc(gsl_interp_steffen, x_.size()), gsl_interp_free) {
    REQUIRE(interp_);
    REQUIRE(gsl_interp_init(interp_.get(), x_.data(), y_.data(), x_.size()) == GSL_SUCCESS);
  }
  double operator()(double x) const {
    return gsl_interp_eval(interp_.get(), x_.data(), y_.data(), x, nullptr);
  }

 private:
  std::vector<double> x_, y_;
  std::unique_ptr<gsl_interp, void (*)(gsl_interp*)> interp_;
};

Query at(const Axes& a, std::size_t im, std::size_t ic, std::size_t ie, std::size_t it, std::size_t is) {
  return Query{.mesh = a.mesh[im].label,
               .concentration_kg_m2 = a.concentration_kg_m2[ic],
               .modulus_Pa = a.modulus_Pa[ie],
               .lambda = std::nullopt,
               .tau = a.tau[it],
               .stress_Pa = a.stress_Pa[is]};
}

Query point(double d_ave, double c, double E, double tau, double sigma) {
  return Query{.mesh = d_ave,
               .concentration_kg_m2 = c,
               .modulus_Pa = E,
               .lambda = std::nullopt,
               .tau = tau,
               .stress_Pa = sigma};
}

/// Axes with one node everywhere except `axis`, which gets the given nodes (mesh: d_ave in m).
Axes line_axes(std::size_t axis, const std::vector<double>& nodes) {
  Axes a;
  a.mesh = {{"30/50", 0.30e-3, 0.60e-3, 0.45e-3}};
  a.concentration_kg_m2 = {8.0};
  a.modulus_Pa = {32e9};
  a.tau = {1.0};
  a.stress_Pa = {40e6};
  switch (axis) {
    case 0:
      a.mesh.clear();
      for (std::size_t i = 0; i < nodes.size(); ++i)
        a.mesh.push_back(
            {std::string(1, 'm').append(std::to_string(i)), 0.5 * nodes[i], 1.5 * nodes[i], nodes[i]});
      break;
    case 1:
      a.concentration_kg_m2 = nodes;
      break;
    case 2:
      a.modulus_Pa = nodes;
      break;
    case 3:
      a.tau = nodes;
      break;
    default:
      a.stress_Pa = nodes;
      break;
  }
  return a;
}

double coord(std::size_t axis, const Mesh& m, double c, double E, double tau, double s) {
  const double v[5] = {m.d_ave_m, c, E, tau, s};
  return v[axis];
}

/// The query at the one-node defaults with coordinate `axis` set to x.
Query line_query(std::size_t axis, double x) {
  Query q = point(0.45e-3, 8.0, 32e9, 1.0, 40e6);
  switch (axis) {
    case 0:
      q.mesh = x;
      break;
    case 1:
      q.concentration_kg_m2 = x;
      break;
    case 2:
      q.modulus_Pa = x;
      break;
    case 3:
      q.tau = x;
      break;
    default:
      q.stress_Pa = x;
      break;
  }
  return q;
}

std::vector<double> random_nodes(std::mt19937& rng, std::size_t n, double x0, double scale) {
  std::uniform_real_distribution<double> gap(0.3, 1.7);
  std::vector<double> x{x0};
  for (std::size_t i = 1; i < n; ++i) x.push_back(x.back() + scale * gap(rng));
  return x;
}

}  // namespace

TEST_CASE("exact at every node, for every field, by label, by d_ave, by E and by lambda") {
  const Surrogate s(
      make_synthetic_table(chanfrac::testing::small_axes(), chanfrac::testing::plausible_response));
  const Table& t = s.table();
  const Axes& a = t.axes;
  std::size_t wrong = 0, checked = 0;
  for (std::size_t im = 0; im < a.mesh.size(); ++im)
    for (std::size_t ic = 0; ic < a.concentration_kg_m2.size(); ++ic)
      for (std::size_t ie = 0; ie < a.modulus_Pa.size(); ++ie)
        for (std::size_t it = 0; it < a.tau.size(); ++it)
          for (std::size_t is = 0; is < a.stress_Pa.size(); ++is) {
            const std::size_t k = a.index(im, ic, ie, it, is);
            Query q = at(a, im, ic, ie, it, is);
            Query qd = q;
            qd.mesh = a.mesh[im].d_ave_m;
            Query ql = q;
            ql.modulus_Pa.reset();
            ql.lambda = a.modulus_Pa[ie] / a.stress_Pa[is];
            for (std::size_t f = 0; f < field_count; ++f) {
              const auto fld = static_cast<Field>(f);
              const double want = t.at(fld, k);
              for (const Query* qq : {&q, &qd, &ql}) {
                const Value v = s.evaluate(fld, *qq);
                wrong += (v.value == want && !v.extrapolated && v.note.empty()) ? 0 : 1;
                ++checked;
              }
            }
          }
  CHECK(checked == 3 * 8 * a.size());
  CHECK(wrong == 0);
}

TEST_CASE("each axis: the windowed evaluation equals GSL's full-axis Steffen spline") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double x0[5] = {0.2e-3, 4.0, 20e9, 0.1, 1e6};
  const double dx[5] = {0.1e-3, 1.0, 3e9, 0.3, 4e6};
  for (std::size_t axis = 0; axis < 5; ++axis) {
    CAPTURE(axis);
    for (const std::size_t n : {3u, 4u, 5u, 12u}) {
      CAPTURE(n);
      const std::vector<double> x = random_nodes(rng, n, x0[axis], dx[axis]);
      std::vector<double> y(n);
      for (double& v : y) v = u(rng) - 0.5;  // non-monotone data: sign changes exercise every slope case
      const Surrogate s(make_synthetic_table(
          line_axes(axis, x), [&](Field, const Mesh& m, double c, double E, double tau, double sig) {
            const double xc = coord(axis, m, c, E, tau, sig);
            return y[static_cast<std::size_t>(std::find(x.begin(), x.end(), xc) - x.begin())];
          }));
      const GslSteffen ref(x, y);
      double worst = 0.0;
      for (int k = 0; k <= 2000; ++k) {
        const double xq = x.front() + (x.back() - x.front()) * k / 2000.0;
        worst = std::max(worst, std::fabs(s.evaluate(Field::porosity, line_query(axis, xq)).value - ref(xq)));
      }
      CHECK(worst < 1e-13);
    }
  }
}

TEST_CASE("two axes: the nested tensor product equals nested full-axis GSL splines (sigma first, then tau)") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Axes a = line_axes(4, random_nodes(rng, 9, 2e6, 6e6));
  a.tau = random_nodes(rng, 7, 0.2, 0.4);
  std::vector<double> data(a.tau.size() * a.stress_Pa.size());
  for (double& v : data) v = u(rng);
  const Surrogate s(make_synthetic_table(a, [&](Field, const Mesh&, double, double, double tau, double sig) {
    const auto it = static_cast<std::size_t>(std::find(a.tau.begin(), a.tau.end(), tau) - a.tau.begin());
    const auto is = static_cast<std::size_t>(std::find(a.stress_Pa.begin(), a.stress_Pa.end(), sig) -
                                             a.stress_Pa.begin());
    return data[it * a.stress_Pa.size() + is];
  }));
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double tau = a.tau.front() + (a.tau.back() - a.tau.front()) * u(rng);
    const double sig = a.stress_Pa.front() + (a.stress_Pa.back() - a.stress_Pa.front()) * u(rng);
    std::vector<double> along_tau;
    for (std::size_t it = 0; it < a.tau.size(); ++it) {
      const std::vector<double> row(
          data.begin() + static_cast<std::ptrdiff_t>(it * a.stress_Pa.size()),
          data.begin() + static_cast<std::ptrdiff_t>((it + 1) * a.stress_Pa.size()));
      along_tau.push_back(GslSteffen(a.stress_Pa, row)(sig));
    }
    const double want = GslSteffen(a.tau, along_tau)(tau);
    Query q = point(0.45e-3, 8.0, 32e9, tau, sig);
    worst = std::max(worst, std::fabs(s.evaluate(Field::porosity, q).value - want));
  }
  CHECK(worst < 1e-13);
}

TEST_CASE(
    "no overshoot: monotone data give a monotone interpolant; a step stays in [0, 1] and flat beside it") {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<double> x = random_nodes(rng, 15, 1e6, 4e6);
  std::vector<double> mono{0.0};
  for (std::size_t i = 1; i < x.size(); ++i)
    mono.push_back(mono.back() + (i % 4 == 0 ? 0.0 : std::pow(u(rng), 3)));
  const std::size_t jump = 7;
  const auto node = [&](double sig) {
    return static_cast<std::size_t>(std::find(x.begin(), x.end(), sig) - x.begin());
  };
  const Surrogate s(
      make_synthetic_table(line_axes(4, x), [&](Field f, const Mesh&, double, double, double, double sig) {
        const std::size_t i = node(sig);
        return f == Field::porosity ? mono[i] : (i >= jump ? 1.0 : 0.0);
      }));
  double prev = -1.0;
  bool monotone = true, bracketed = true, step_bounded = true, flat = true;
  for (int k = 0; k <= 5000; ++k) {
    const double sig = x.front() + (x.back() - x.front()) * k / 5000.0;
    const double v = s.evaluate(Field::porosity, line_query(4, sig)).value;
    const double w = s.evaluate(Field::channel_aperture, line_query(4, sig)).value;
    monotone = monotone && v >= prev;
    prev = v;
    const std::size_t i = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), sig) - x.begin()) - 1, x.size() - 2);
    bracketed = bracketed && v >= mono[i] && v <= mono[i + 1];
    step_bounded = step_bounded && w >= 0.0 && w <= 1.0;
    if (sig < x[jump - 1]) flat = flat && w == 0.0;
    if (sig > x[jump]) flat = flat && w == 1.0;
  }
  CHECK(monotone);
  CHECK(bracketed);
  CHECK(step_bounded);
  CHECK(flat);
}

TEST_CASE("five axes: every value lies within the data at the corners of its grid cell") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Surrogate s(
      make_synthetic_table(chanfrac::testing::small_axes(),
                           [&](Field, const Mesh&, double, double, double, double) { return u(rng); }));
  const Axes& a = s.table().axes;
  const auto cell = [](const std::vector<double>& xs, double v) {
    return std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), v) - xs.begin()) - 1, xs.size() - 2);
  };
  std::vector<double> d_ave;
  for (const Mesh& m : a.mesh) d_ave.push_back(m.d_ave_m);
  bool inside = true;
  for (int k = 0; k < 2000; ++k) {
    const double q[5] = {d_ave.front() + (d_ave.back() - d_ave.front()) * u(rng),
                         a.concentration_kg_m2.front() + 4.0 * u(rng), a.modulus_Pa.front() + 13e9 * u(rng),
                         a.tau.front() + (a.tau.back() - a.tau.front()) * u(rng),
                         a.stress_Pa.front() + (a.stress_Pa.back() - a.stress_Pa.front()) * u(rng)};
    const std::size_t i[5] = {cell(d_ave, q[0]), cell(a.concentration_kg_m2, q[1]), cell(a.modulus_Pa, q[2]),
                              cell(a.tau, q[3]), cell(a.stress_Pa, q[4])};
    double lo = 1e300, hi = -1e300;
    for (int corner = 0; corner < 32; ++corner) {
      const auto b = [&](int bit) { return static_cast<std::size_t>((corner >> bit) & 1); };
      const double v = s.table().at(Field::porosity,
                                    a.index(i[0] + b(0), i[1] + b(1), i[2] + b(2), i[3] + b(3), i[4] + b(4)));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    const double v = s.evaluate(Field::porosity, point(q[0], q[1], q[2], q[3], q[4])).value;
    inside = inside && v >= lo - 1e-15 && v <= hi + 1e-15;
  }
  CHECK(inside);
}

TEST_CASE("continuous: values at x - 1e-9 and x + 1e-9 agree, at nodes (stencil switch) and between") {
  const Surrogate s(
      make_synthetic_table(chanfrac::testing::small_axes(), chanfrac::testing::plausible_response));
  const Axes& a = s.table().axes;
  const double base[5] = {0.5e-3, 7.3, 33e9, 1.1, 31e6};
  const double scale[5] = {1e-3, 1.0, 1e9, 1.0, 1e6};  // δ = 1e-9 in the axis's display unit
  std::vector<std::vector<double>> nodes{{}, a.concentration_kg_m2, a.modulus_Pa, a.tau, a.stress_Pa};
  for (const Mesh& m : a.mesh) nodes[0].push_back(m.d_ave_m);
  double worst = 0.0;
  for (std::size_t axis = 0; axis < 5; ++axis) {
    std::vector<double> xs = nodes[axis];
    xs.push_back(base[axis]);
    for (double x : xs) {
      const double d = 1e-9 * scale[axis];
      if (x - d < nodes[axis].front() || x + d > nodes[axis].back()) continue;
      double q0[5], q1[5];
      std::copy(base, base + 5, q0);
      std::copy(base, base + 5, q1);
      q0[axis] = x - d;
      q1[axis] = x + d;
      for (const Field f : {Field::porosity, Field::channel_aperture, Field::tensile_failures}) {
        const double v0 = s.evaluate(f, point(q0[0], q0[1], q0[2], q0[3], q0[4])).value;
        const double v1 = s.evaluate(f, point(q1[0], q1[1], q1[2], q1[3], q1[4])).value;
        worst = std::max(worst, std::fabs(v1 - v0) / std::max(std::fabs(v0), 1e-300));
      }
    }
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("a function linear along each axis (multilinear) is reproduced exactly everywhere") {
  const auto f = [](Field, const Mesh& m, double c, double E, double tau, double sig) {
    return (1.0 + 2e3 * m.d_ave_m) * (3.0 - 0.1 * c) * (1.0 + E / 1e10) * (2.0 + tau) * (1.0 + sig / 1e7) +
           0.5 * tau - sig / 1e8;
  };
  const Surrogate s(make_synthetic_table(chanfrac::testing::small_axes(), f));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Axes& a = s.table().axes;
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Mesh m{"", 0.0, 0.0,
                 a.mesh.front().d_ave_m + (a.mesh.back().d_ave_m - a.mesh.front().d_ave_m) * u(rng)};
    const double c = 6.0 + 4.0 * u(rng), E = 28e9 + 13e9 * u(rng), tau = 0.2 + 2.8 * u(rng),
                 sig = 2.5e6 + 60e6 * u(rng);
    const double want = f(Field::porosity, m, c, E, tau, sig);
    const double got = s.evaluate(Field::porosity, point(m.d_ave_m, c, E, tau, sig)).value;
    worst = std::max(worst, std::fabs(got - want) / std::fabs(want));
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("a two-node axis interpolates linearly") {
  const Surrogate s(
      make_synthetic_table(chanfrac::testing::tiny_axes(), chanfrac::testing::plausible_response));
  const Axes& a = s.table().axes;
  Query q = at(a, 0, 0, 0, 1, 2);
  q.concentration_kg_m2 = 0.25 * a.concentration_kg_m2[0] + 0.75 * a.concentration_kg_m2[1];
  const double v0 = s.table().at(Field::pillar_height, a.index(0, 0, 0, 1, 2));
  const double v1 = s.table().at(Field::pillar_height, a.index(0, 1, 0, 1, 2));
  CHECK(s.evaluate(Field::pillar_height, q).value == doctest::Approx(0.25 * v0 + 0.75 * v1).epsilon(1e-14));
}

TEST_CASE("outside the table: refused with axis, value and range; or clamped, marked and noted") {
  const Surrogate s(
      make_synthetic_table(chanfrac::testing::small_axes(), chanfrac::testing::plausible_response));
  const Axes& a = s.table().axes;
  Query q = at(a, 1, 1, 1, 3, 24);
  q.stress_Pa = 70e6;
  CHECK_THROWS_WITH_AS(s.evaluate(Field::porosity, q), doctest::Contains("stress = 70 MPa"), OutOfTable);
  CHECK_THROWS_WITH_AS(s.evaluate(Field::porosity, q), doctest::Contains("[2.5 MPa, 62.5 MPa]"), OutOfTable);
  const Value v = s.evaluate(Field::porosity, q, true);
  CHECK(v.extrapolated);
  CHECK(v.note.find("stress") != std::string::npos);
  CHECK(v.note.find("clamped to 62.5 MPa") != std::string::npos);
  CHECK(v.value == s.table().at(Field::porosity, a.index(1, 1, 1, 3, 24)));

  Query qt = at(a, 1, 1, 1, 3, 10);
  qt.tau = 0.05;
  CHECK_THROWS_WITH_AS(s.evaluate(Field::porosity, qt), doctest::Contains("tau = 0.05"), OutOfTable);
  qt.mesh = 1.0e-3;  // coarser than 20/40
  const Value w = s.evaluate(Field::porosity, qt, true);
  CHECK(w.extrapolated);
  CHECK(w.note.find("tau") != std::string::npos);
  CHECK(w.note.find("mesh d_ave = 1 mm") != std::string::npos);
  CHECK(w.value == s.table().at(Field::porosity, a.index(2, 1, 1, 0, 10)));

  Query ql = at(a, 0, 0, 0, 0, 0);
  ql.modulus_Pa.reset();
  ql.lambda = 50e9 / a.stress_Pa[0];  // E = 50 GPa, above 41 GPa
  CHECK_THROWS_WITH_AS(s.evaluate(Field::porosity, ql), doctest::Contains("lambda"), OutOfTable);
  CHECK_THROWS_WITH_AS(s.evaluate(Field::porosity, ql), doctest::Contains("50 GPa"), OutOfTable);

  Query qm = at(a, 0, 0, 0, 0, 0);
  qm.mesh = std::string("16/30");
  CHECK_THROWS_WITH_AS(s.evaluate(Field::porosity, qm, true), doctest::Contains("40/70, 30/50, 20/40"),
                       OutOfTable);

  const Value inside = s.evaluate(Field::porosity, point(0.5e-3, 7.0, 30e9, 1.1, 30e6));
  CHECK_FALSE(inside.extrapolated);
  CHECK(inside.note.empty());
}

TEST_CASE("a one-node axis needs an exact match (to rounding)") {
  const Surrogate s(
      make_synthetic_table(line_axes(3, {0.5, 1.0, 2.0}), chanfrac::testing::plausible_response));
  CHECK_NOTHROW(s.evaluate(Field::porosity, line_query(3, 1.5)));
  CHECK_NOTHROW(s.evaluate(Field::porosity, line_query(1, 8.0 * (1.0 + 1e-15))));
  CHECK_THROWS_WITH_AS(s.evaluate(Field::porosity, line_query(1, 8.01)), doctest::Contains("concentration"),
                       OutOfTable);
  CHECK(s.evaluate(Field::porosity, line_query(1, 8.01), true).extrapolated);
}

TEST_CASE("a stencil touching an invalid node is refused; queries away from it are not") {
  const Axes axes = chanfrac::testing::small_axes();
  const Surrogate s(make_synthetic_table(axes, chanfrac::testing::plausible_response,
                                         [](const Mesh& m, double c, double E, double tau, double sig) {
                                           return !(m.label == "30/50" && c == 8.0 && E == 32e9 &&
                                                    tau == 1.0 && sig == 30e6);
                                         }));
  // Between σ 27.5 and 30 MPa: the stencil includes the masked node.
  CHECK_THROWS_WITH_AS(s.evaluate(Field::porosity, Query{.mesh = std::string("30/50"),
                                                         .concentration_kg_m2 = 8.0,
                                                         .modulus_Pa = 32e9,
                                                         .lambda = std::nullopt,
                                                         .tau = 1.0,
                                                         .stress_Pa = 28e6}),
                       doctest::Contains("no valid DEM result"), OutOfTable);
  // Two intervals away along σ the window (4 nodes) no longer reaches it.
  CHECK_NOTHROW(s.evaluate(Field::porosity, Query{.mesh = std::string("30/50"),
                                                  .concentration_kg_m2 = 8.0,
                                                  .modulus_Pa = 32e9,
                                                  .lambda = std::nullopt,
                                                  .tau = 1.0,
                                                  .stress_Pa = 36e6}));
  // At a valid node next to it: exact node, stencil of one.
  CHECK_NOTHROW(s.evaluate(Field::porosity, Query{.mesh = std::string("30/50"),
                                                  .concentration_kg_m2 = 8.0,
                                                  .modulus_Pa = 32e9,
                                                  .lambda = std::nullopt,
                                                  .tau = 1.0,
                                                  .stress_Pa = 32.5e6}));
}

TEST_CASE("label and d_ave queries agree at mesh nodes; lambda and E queries agree everywhere") {
  const Surrogate s(
      make_synthetic_table(chanfrac::testing::small_axes(), chanfrac::testing::plausible_response));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const Mesh& m = s.table().axes.mesh[static_cast<std::size_t>(k % 3)];
    const double c = 6.0 + 4.0 * u(rng), tau = 0.2 + 2.8 * u(rng), sig = 10e6 + 50e6 * u(rng);
    const double E = 28e9 + 13e9 * u(rng);
    const Query by_label{.mesh = m.label,
                         .concentration_kg_m2 = c,
                         .modulus_Pa = E,
                         .lambda = std::nullopt,
                         .tau = tau,
                         .stress_Pa = sig};
    Query by_d = by_label;
    by_d.mesh = m.d_ave_m;
    Query by_lambda = by_label;
    by_lambda.modulus_Pa.reset();
    by_lambda.lambda = E / sig;
    const double v = s.evaluate(Field::channel_aperture, by_label).value;
    CHECK(s.evaluate(Field::channel_aperture, by_d).value == v);
    worst = std::max(worst, std::fabs(s.evaluate(Field::channel_aperture, by_lambda).value - v) / v);
    CHECK(s.d_ave_m(by_label) == m.d_ave_m);
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("bad queries are invalid_argument") {
  const Surrogate s(
      make_synthetic_table(chanfrac::testing::tiny_axes(), chanfrac::testing::plausible_response));
  Query q = point(0.5e-3, 8.0, 30e9, 1.0, 30e6);
  q.lambda = 1000.0;
  CHECK_THROWS_AS(s.evaluate(Field::porosity, q), std::invalid_argument);
  q.modulus_Pa.reset();
  q.lambda.reset();
  CHECK_THROWS_AS(s.evaluate(Field::porosity, q), std::invalid_argument);
  CHECK_THROWS_AS(s.evaluate(Field::porosity, point(0.5e-3, std::nan(""), 30e9, 1.0, 30e6)),
                  std::invalid_argument);
  CHECK_THROWS_AS(s.evaluate(Field::porosity, point(-1.0, 8.0, 30e9, 1.0, 30e6)), std::invalid_argument);
}

TEST_CASE("timing of one evaluate() on a [3, 3, 4, 10, 25] table (reported, not asserted)") {
  const Surrogate s(
      make_synthetic_table(chanfrac::testing::small_axes(), chanfrac::testing::plausible_response));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int n = 20000;
  std::vector<Query> qs;
  for (int k = 0; k < n; ++k) {
    qs.push_back(point(0.315e-3 + 0.315e-3 * u(rng), 6.0 + 4.0 * u(rng), 28e9 + 13e9 * u(rng),
                       0.2 + 2.8 * u(rng), 2.5e6 + 60e6 * u(rng)));
  }
  double sum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const Query& q : qs) sum += s.evaluate(Field::channel_aperture, q).value;
  const auto t1 = std::chrono::steady_clock::now();
  const double us = std::chrono::duration<double, std::micro>(t1 - t0).count() / n;
  MESSAGE("surrogate evaluate(): " << us << " us per call (interior points, table [3, 3, 4, 10, 25], " << n
                                   << " calls)");
  CHECK(std::isfinite(sum));
}
