#pragma once
// Surrogate over the response table (DESIGN.md §7): tensor-product monotone (Steffen) interpolation,
// exact at nodes, C¹ along each axis, never outside the range of the data it interpolates.
//
// Along each axis, nested from σ outwards (σ, τ, E, c, mesh):
//   ≥ 3 nodes: Steffen's monotone cubic (M. Steffen, A&A 239, 443 (1990); the scheme and end-slope rule
//              of GSL's gsl_interp_steffen): on [x_i, x_{i+1}] a cubic Hermite with node slopes
//              y'_i = (sgn s_{i-1} + sgn s_i)·min(|s_{i-1}|, |s_i|, |p_i|/2),
//              p_i = (s_{i-1} h_i + s_i h_{i-1})/(h_{i-1} + h_i), s = secants, h = spacings, and the end
//              slopes equal to the end secants. No overshoot: each interval's cubic is monotone, so
//              values stay between the interval's end values. Linear data are reproduced exactly.
//   2 nodes:   linear.   1 node: the query must equal the node (else outside the table).
// Only nodes i−1..i+2 influence [x_i, x_{i+1}], so the evaluation reads a ≤ 4-node window per axis
// (1 node when the query is a node, within a relative 1e-12), which equals the full-axis spline.
// The mesh axis' coordinate is d_ave; a mesh label selects its node exactly. With λ given,
// E = λ·σ_query. Cost: ~5 µs per evaluate() for a [3, 3, 4, 10, 25] table (test_surrogate_interpolator).
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "surrogate/table.hpp"

namespace chanfrac::surrogate {

/// A point in the table's space. Mesh as a label ("20/40") or as d_ave [m]; E directly or as λ = E/σ.
struct Query {
  std::variant<std::string, double> mesh;  ///< label, or d_ave in m
  double concentration_kg_m2;
  std::optional<double> modulus_Pa;  ///< give exactly one of modulus_Pa / lambda
  std::optional<double> lambda;
  double tau;
  double stress_Pa;
};

struct Value {
  double value;
  bool extrapolated;  ///< true if any coordinate lay outside its axis (clamped to the edge)
  std::string note;   ///< which axes were outside and by how much; empty otherwise
  /// The query's cell (per axis the bracketing nodes, or the node it sits on) has a closed corner
  /// (docs/formats.md "Node states"): a field is then NaN; evaluate_nodes interpolates anyway.
  bool closed_cell = false;
};

/// A node handed to Surrogate::evaluate_nodes' callback: its indices [mesh, c, E, τ, σ], flat index and
/// whether it is closed (else it is valid; a hole in the stencil throws before the callback).
struct NodeRef {
  std::array<std::size_t, 5> index;
  std::size_t flat;
  bool closed;
};

/// The conventional reference's stored fields (Table::conventional).
enum class ConventionalField { porosity, thickness };

class OutOfTable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Surrogate {
 public:
  explicit Surrogate(Table table);
  const Table& table() const { return table_; }

  /// Interpolated field at q (const, no internal state: safe to call from many threads). Outside the table:
  /// throws OutOfTable naming the axis, value and range, unless allow_extrapolation, in which case the
  /// coordinate is clamped to the nearest edge and the Value says so. Throws OutOfTable too if a node the
  /// stencil needs is a hole (neither valid nor closed). Closed nodes (docs/formats.md "Node states"):
  /// if the query's cell has a closed corner the value is NaN and Value::closed_cell is set; a closed
  /// node outside the cell shortens that axis' window so it is not read. Tables without closed nodes
  /// interpolate exactly as before.
  Value evaluate(Field f, const Query& q, bool allow_extrapolation = false) const;

  /// A value per node, `value(node)` (closed nodes included: the caller gives their value, e.g. K = 0),
  /// interpolated by the same scheme over the full stencil. OutOfTable at a hole, as evaluate.
  using NodeValue = std::function<double(const NodeRef&)>;
  Value evaluate_nodes(const Query& q, const NodeValue& value, bool allow_extrapolation = false) const;

  /// The same two on the conventional reference grid (its own τ axis); OutOfTable if the table has none.
  bool has_conventional() const { return table_.conventional.has_value(); }
  Value evaluate_conventional(ConventionalField f, const Query& q, bool allow_extrapolation = false) const;
  Value evaluate_conventional_nodes(const Query& q, const NodeValue& value,
                                    bool allow_extrapolation = false) const;

  /// d_ave [m] of the query's mesh (label looked up, or the number itself).
  double d_ave_m(const Query& q) const;

 private:
  const ConventionalGrid& conventional_grid() const;
  void check_mesh(const Query& q) const;
  Table table_;
  std::vector<double> mesh_d_ave_;  ///< d_ave of each mesh, the mesh axis's coordinate
};

}  // namespace chanfrac::surrogate
