#pragma once
// Surrogate over the response table (DESIGN.md §7): tensor-product monotone (Steffen) interpolation,
// exact at nodes, C¹ along each axis, never outside the range of the data it interpolates.
#include <optional>
#include <string>
#include <variant>

#include "surrogate/table.hpp"

namespace chanfrac::surrogate {

/// A point in the table's space. Mesh as a label ("20/40") or as d_ave [m]; E directly or as λ = E/σ.
struct Query {
  std::variant<std::string, double> mesh;  ///< label, or d_ave in m
  double concentration_kg_m2;
  std::optional<double> modulus_Pa;        ///< give exactly one of modulus_Pa / lambda
  std::optional<double> lambda;
  double tau;
  double stress_Pa;
};

struct Value {
  double value;
  bool extrapolated;       ///< true if any coordinate lay outside its axis (clamped to the edge)
  std::string note;        ///< which axes were outside and by how much; empty otherwise
};

class OutOfTable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Surrogate {
 public:
  explicit Surrogate(Table table);
  const Table& table() const { return table_; }

  /// Interpolated field at q. Outside the table: throws OutOfTable naming the axis, value and range,
  /// unless allow_extrapolation, in which case the coordinate is clamped to the nearest edge and the
  /// Value says so. Throws OutOfTable too if a node the stencil needs is invalid (mask).
  Value evaluate(Field f, const Query& q, bool allow_extrapolation = false) const;

  /// d_ave [m] of the query's mesh (label looked up, or the number itself).
  double d_ave_m(const Query& q) const;

 private:
  Table table_;
};

}  // namespace chanfrac::surrogate
