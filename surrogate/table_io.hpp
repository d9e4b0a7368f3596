#pragma once
// HDF5 file format of the response table (DESIGN.md §6). Layout:
//   /axes/{mesh_label, mesh_d_min, mesh_d_max, mesh_d_ave, concentration, modulus, tau, stress}  (+ "units")
//   /fields/<name> and /fields/<name>_spread, shape [mesh, conc, E, τ, σ], chunked + deflate (+ "units")
//   /fields/valid (uint8), /fields/seeds (int)
//   root attributes: schema_version, generator_version, git_commit, created_utc, plan, rock_model, geometry
#include <filesystem>
#include <stdexcept>
#include <string>

#include "surrogate/table.hpp"

namespace chanfrac::surrogate {

/// Any problem reading a table: the message names the file and the dataset/attribute at fault.
class TableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Write atomically (temporary file in the same folder, then rename).
void write_table(const std::filesystem::path& file, const Table& table);

/// Read and validate: schema version, units attributes, shapes, monotone axes. Throws TableError.
Table read_table(const std::filesystem::path& file);

}  // namespace chanfrac::surrogate
