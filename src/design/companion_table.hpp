#pragma once
// Where the table for a mesh the given table lacks may be (the plan key output_per_mesh writes it,
// docs/campaign.md): T-<mesh>.h5 beside T.h5, or, when T is itself a per-mesh table B-<tag>.h5, B.h5
// and B-<mesh>.h5 (tags: surrogate::mesh_file_tag of the catalogued meshes, model::proppant_meshes).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "surrogate/table.hpp"

namespace chanfrac::design {

/// The candidate files in search order (they need not exist); none when `table` holds `mesh` or
/// `mesh` is empty.
std::vector<std::filesystem::path> companion_table_candidates(const std::filesystem::path& table_file,
                                                              const surrogate::Table& table,
                                                              const std::string& mesh);

/// The first candidate that exists, reads as a table and holds `mesh`; unreadable files are skipped.
std::optional<std::filesystem::path> companion_table(const std::filesystem::path& table_file,
                                                     const surrogate::Table& table, const std::string& mesh);

}  // namespace chanfrac::design
