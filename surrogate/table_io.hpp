#pragma once
// HDF5 file format of the response table (DESIGN.md §6). The layout's home is docs/formats.md "Response
// table (HDF5): schema 3"; in short (schema 3 adds /fields/closed, the optional /seeds group — /seeds/seed
// [S] and /seeds/<field>, /seeds/state [.., S] — and the optional /conventional and /conventional_seeds
// groups; schema 2 files have none of them and read as tables without closed nodes):
//   /axes/mesh_label     fixed-length strings [n_mesh]                       units "label"
//   /axes/mesh_d_min, mesh_d_max, mesh_d_ave   float64 [n_mesh]              units "m"
//   /axes/concentration  float64 [n_c]   areal proppant mass                 units "kg/m^2"
//   /axes/modulus        float64 [n_E]   rock Young's modulus                units "Pa"
//   /axes/tau            float64 [n_tau] t_p/t_f                              units "1"
//   /axes/stress         float64 [n_sigma] closure stress                    units "Pa"
//   /fields/<name> and /fields/<name>_spread, float64 [n_mesh, n_c, n_E, n_tau, n_sigma], units from
//       field_units() ("1" or "m"); names from field_name(); chunked, shuffle + deflate(6)
//   /fields/valid (uint8, 1 = finished node) and /fields/seeds (int32), same shape, units "1"
//   root attributes: schema_version (int32), and the strings generator_version, git_commit,
//       created_utc (ISO 8601), plan (the campaign plan text), rock_model, geometry
// Integrity (schema 2): every dataset is chunked with the Fletcher-32 filter (last in the pipeline, so it
// covers the stored bytes; HDF5 verifies it on every read), the file uses the HDF5 1.10 format
// (checksummed superblock, object headers and chunk indexes) and string attributes are fixed-length
// (kept in the checksummed object header). Schema 1 (the same layout, contiguous axes, no checksums) is
// still read, without the integrity check; Provenance::checksummed and `table info` say which.
//       created_utc (ISO 8601), plan (the campaign plan text), rock_model, geometry, grain_size
//       ("paper-radius" or "sieve-diameter"), and initial_pillar_height_m (float64, the DEM pillar's h0)
//   Older tables lack the last two, and read_table fills them in by these rules (the one place they
//   live): grain_size absent ⇒ "paper-radius" (every such table was made so); initial_pillar_height_m
//   absent ⇒ the plan text's `pillar_height_mm = X` line ([resolution]) if it has one, else 6 mm
//   (unrecorded_pillar_height_m); Provenance::initial_pillar_height_source says which.
// Every axis is strictly increasing (mesh by d_ave). Values at invalid nodes are NaN and ignored.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "surrogate/table.hpp"

namespace chanfrac::surrogate {

/// Any problem with a table file's content (bad input, as std::invalid_argument): the message names the
/// file and the dataset/attribute at fault.
class TableError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Write atomically (temporary file in the same folder, then rename): a reader never sees a partial
/// table. An empty provenance.created_utc is filled with the current UTC time. Throws
/// std::invalid_argument if validate_response(table) fails, std::system_error (an environment problem: no
/// such folder, no permission, disk full) if the file cannot be written.
void write_table(const std::filesystem::path& file, const Table& table);

/// Read and validate. Throws TableError "<file>: <dataset or attribute>: <problem>" for: a missing or
/// non-HDF5 file, a corrupt (e.g. truncated) file or a checksum mismatch, a schema_version outside
/// [oldest_schema_version, schema_version], a schema-2 dataset without its checksum, a missing dataset or
/// attribute, missing or wrong units, a declared size above the reader's limits (checked before any
/// allocation: 100000 entries per axis, 10^7 nodes), a shape that does not match the axes, an axis not
/// strictly increasing, or a value at a valid node outside its allowed range (validate_response()). Schema 1
/// files (no checksums) are read without the integrity check; Provenance::checksummed says which.
Table read_table(const std::filesystem::path& file);

/// The `pillar_height_mm = X` line of a plan text in m, NaN if it has none (the rule read_table applies to
/// tables without initial_pillar_height_m).
double pillar_height_from_plan_text_m(const std::string& plan_text);

}  // namespace chanfrac::surrogate
