#pragma once
// Internal to surrogate (included only by table_io.cpp and table_read.cpp, the files that include HDF5):
// the dataset names and units of the schema (table_io.hpp), the reader's size limits, and the HDF5
// error text helper.
#include <H5Cpp.h>

#include <cstddef>
#include <string>

namespace chanfrac::surrogate::detail {

inline constexpr int rank5 = 5;
inline constexpr int rank6 = 6;  ///< per-seed datasets: the grid and a trailing seed axis (schema 3)
inline constexpr const char* units_attr = "units";

/// One 1-D axis dataset: its name under /axes and its units.
struct AxisSpec {
  const char* name;
  const char* units;
};
inline constexpr AxisSpec ax_label{"mesh_label", "label"};
inline constexpr AxisSpec ax_d_min{"mesh_d_min", "m"};
inline constexpr AxisSpec ax_d_max{"mesh_d_max", "m"};
inline constexpr AxisSpec ax_d_ave{"mesh_d_ave", "m"};
inline constexpr AxisSpec ax_conc{"concentration", "kg/m^2"};
inline constexpr AxisSpec ax_modulus{"modulus", "Pa"};
inline constexpr AxisSpec ax_tau{"tau", "1"};
inline constexpr AxisSpec ax_stress{"stress", "Pa"};
inline constexpr AxisSpec ax_conventional_tau{"tau", "1"};  ///< /conventional/tau (schema 3)

inline constexpr const char* root_string_attrs[] = {"generator_version", "git_commit", "created_utc", "plan",
                                                    "rock_model",        "geometry"};

/// Reader limits, checked on the declared sizes before anything is allocated: entries per axis, bytes
/// per mesh label or string attribute, and nodes of the 5-D grid (1e7 nodes ≈ 1.3 GB of fields).
inline constexpr std::size_t max_axis_entries = 100000;
inline constexpr std::size_t max_string_bytes = 1 << 20;
inline constexpr std::size_t max_label_bytes = 256;
inline constexpr std::size_t max_table_nodes = 10000000;

/// The HDF5 exception's message plus, when HDF5's error stack still holds it, the root cause
/// (e.g. "truncated file: eof = ..."). Call straight from the catch block.
std::string hdf5_detail(const H5::Exception& e);

}  // namespace chanfrac::surrogate::detail
