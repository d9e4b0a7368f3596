// Sobol indices: GSL Sobol sequence for the sample matrices (held in Eigen), Saltelli 2010 first-order
// and Jansen total estimators, evaluated at N and 2N rows.
#include "report/sobol.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "model/gsl.hpp"

namespace chanfrac::report {

namespace {

/// The first `rows` points of the `dims`-dimensional Sobol sequence, one point per row.
Eigen::MatrixXd sobol_points(std::size_t rows, std::size_t dims) {
  model::gsl::SobolSequence q(dims);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(dims));
  std::vector<double> point(dims);
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    q.next(point.data());
    for (Eigen::Index c = 0; c < m.cols(); ++c) m(r, c) = point[static_cast<std::size_t>(c)];
  }
  return m;
}

double call(const UnitModel& model, const Eigen::RowVectorXd& row) {
  return model(std::span<const double>(row.data(), static_cast<std::size_t>(row.size())));
}

/// Estimators over the first n rows of the evaluations (fA, fB: n-vectors; fAB: column i = f(A_B^(i))).
SobolEstimate estimate(const Eigen::VectorXd& fA, const Eigen::VectorXd& fB, const Eigen::MatrixXd& fAB,
                       Eigen::Index n) {
  const Eigen::Index d = fAB.cols();
  std::vector<Eigen::Index> rows;
  rows.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) {
    bool finite = std::isfinite(fA(j)) && std::isfinite(fB(j));
    for (Eigen::Index i = 0; i < d && finite; ++i) finite = std::isfinite(fAB(j, i));
    if (finite) rows.push_back(j);
  }
  SobolEstimate e;
  e.samples = static_cast<std::size_t>(n);
  e.dropped = static_cast<std::size_t>(n) - rows.size();
  if (rows.size() < 8) {
    throw TooFewFiniteRows(
        fmt::format("sobol: only {} of {} sample rows have finite model values", rows.size(), n));
  }
  const auto m = static_cast<double>(rows.size());
  double sum = 0.0;
  for (const auto j : rows) sum += fA(j) + fB(j);
  e.mean = sum / (2.0 * m);
  double ss = 0.0;
  for (const auto j : rows) {
    ss += (fA(j) - e.mean) * (fA(j) - e.mean) + (fB(j) - e.mean) * (fB(j) - e.mean);
  }
  e.variance = ss / (2.0 * m - 1.0);
  if (!(e.variance > 0.0)) throw std::runtime_error("sobol: the model output has zero variance");
  e.first_order.assign(static_cast<std::size_t>(d), 0.0);
  e.total.assign(static_cast<std::size_t>(d), 0.0);
  for (Eigen::Index i = 0; i < d; ++i) {
    double s1 = 0.0, st = 0.0;
    for (const auto j : rows) {
      s1 += fB(j) * (fAB(j, i) - fA(j));
      st += (fA(j) - fAB(j, i)) * (fA(j) - fAB(j, i));
    }
    e.first_order[static_cast<std::size_t>(i)] = s1 / m / e.variance;
    e.total[static_cast<std::size_t>(i)] = st / (2.0 * m) / e.variance;
  }
  return e;
}

}  // namespace

SobolResult sobol_indices(const UnitModel& model, std::size_t dimensions, std::size_t samples,
                          double tolerance) {
  if (dimensions < 1 || dimensions > 20) {
    throw std::invalid_argument(
        fmt::format("sobol: dimensions = {} outside the supported range [1, 20]", dimensions));
  }
  if (samples < 8) throw std::invalid_argument(fmt::format("sobol: samples = {} must be ≥ 8", samples));
  if (!(tolerance > 0.0)) {
    throw std::invalid_argument(fmt::format("sobol: tolerance = {} must be > 0", tolerance));
  }
  const auto d = static_cast<Eigen::Index>(dimensions);
  const auto n2 = static_cast<Eigen::Index>(2 * samples);
  const Eigen::MatrixXd points = sobol_points(2 * samples, 2 * dimensions);
  const Eigen::MatrixXd A = points.leftCols(d);
  const Eigen::MatrixXd B = points.rightCols(d);

  Eigen::VectorXd fA(n2), fB(n2);
  Eigen::MatrixXd fAB(n2, d);
  for (Eigen::Index j = 0; j < n2; ++j) {
    fA(j) = call(model, A.row(j));
    fB(j) = call(model, B.row(j));
    for (Eigen::Index i = 0; i < d; ++i) {
      Eigen::RowVectorXd row = A.row(j);
      row(i) = B(j, i);
      fAB(j, i) = call(model, row);
    }
  }

  SobolResult r;
  r.at_n = estimate(fA, fB, fAB, n2 / 2);
  r.at_2n = estimate(fA, fB, fAB, n2);
  for (std::size_t i = 0; i < dimensions; ++i) {
    r.max_change = std::max({r.max_change, std::abs(r.at_2n.first_order[i] - r.at_n.first_order[i]),
                             std::abs(r.at_2n.total[i] - r.at_n.total[i])});
  }
  r.tolerance = tolerance;
  r.converged = r.max_change < tolerance;
  r.evaluations = static_cast<std::size_t>(n2) * (dimensions + 2);
  return r;
}

}  // namespace chanfrac::report
