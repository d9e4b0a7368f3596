#pragma once
// Variance-based global sensitivity (Sobol indices) with quasi-random sampling.
//
// For Y = f(X₁, …, X_d) with independent inputs, the first-order index S_i = V[E(Y|X_i)] / V(Y) and the
// total index ST_i = E[V(Y|X_~i)] / V(Y). Estimated from two N × d sample matrices A, B of the unit
// hypercube (rows = points; columns = inputs) and the d matrices A_B^(i) (A with column i taken from B),
// using the estimators of Saltelli et al. (2010), "Variance based sensitivity analysis of model output.
// Design and estimator for the total sensitivity index", Comput. Phys. Commun. 181, 259–270, Table 2:
//   S_i  V ≈ (1/N) Σ_j f(B)_j (f(A_B^(i))_j − f(A)_j)          (Saltelli 2010, Table 2 (b))
//   ST_i V ≈ (1/(2N)) Σ_j (f(A)_j − f(A_B^(i))_j)²             (Jansen 1999, Table 2 (f))
// with V the sample variance of f over the rows of A and B together. [A | B] are the first N points of
// GSL's 2d-dimensional Sobol sequence (gsl_qrng_sobol, d ≤ 20). The model is evaluated N (d + 2) times.
//
// Convergence check: the same estimators at N and at 2N points (the 2N set extends the N set, so the
// first N rows are reused); the largest |index(2N) − index(N)| over all indices is reported.
#include <cstddef>
#include <functional>
#include <span>
#include <stdexcept>
#include <vector>

namespace chanfrac::report {

/// A model on the unit hypercube: u ∈ [0, 1)^d ↦ Y. Return NaN where the model has no value (e.g. an
/// invalid table node); every sample row touching a NaN is dropped from the estimates and counted.
using UnitModel = std::function<double(std::span<const double> u)>;

struct SobolEstimate {
  std::size_t samples = 0;          ///< N, rows of A (and of B) used
  std::size_t dropped = 0;          ///< rows dropped because some evaluation was NaN
  double mean = 0.0;                ///< mean of Y over A and B
  double variance = 0.0;            ///< V(Y) over A and B
  std::vector<double> first_order;  ///< S_i, size d
  std::vector<double> total;        ///< ST_i, size d
};

struct SobolResult {
  SobolEstimate at_n;           ///< estimate from N rows
  SobolEstimate at_2n;          ///< estimate from 2N rows (the reported one)
  double max_change = 0.0;      ///< max_i max(|S_i(2N) − S_i(N)|, |ST_i(2N) − ST_i(N)|)
  double tolerance = 0.0;       ///< the tolerance max_change was compared with
  bool converged = false;       ///< max_change < tolerance
  std::size_t evaluations = 0;  ///< model calls made, 2N (d + 2)
};

/// Sobol first-order and total indices of `model` over [0, 1)^dimensions at N = `samples` and 2N
/// (see the file comment). Throws std::invalid_argument unless 1 ≤ dimensions ≤ 20, samples ≥ 8 and
/// tolerance > 0, TooFewFiniteRows if fewer than 8 rows remain after dropping, and std::runtime_error
/// if V(Y) = 0.
/// Too few sample rows with finite model values (the table's holes cover most of the domain): the
/// indices cannot be estimated. The report names the figure it could not draw and goes on.
class TooFewFiniteRows : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

SobolResult sobol_indices(const UnitModel& model, std::size_t dimensions, std::size_t samples,
                          double tolerance);

}  // namespace chanfrac::report
