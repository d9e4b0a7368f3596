#pragma once
// Where a command finds the response table it was not given: the one lookup order of chanfrac (README,
// `chanfrac design --help`): --table FILE, then $CHANFRAC_TABLE, then the install's
// share/chanfrac/tables/default.h5 (beside bin/ of the running executable), then the source tree's
// data/tables/default.h5 (the build's own checkout). Never the working directory.
#include <filesystem>
#include <string>
#include <vector>

namespace chanfrac::cli {

/// The default locations tried without --table, in order, each once; `why` says where each comes from.
struct TableCandidate {
  std::filesystem::path path;
  std::string why;
};
std::vector<TableCandidate> default_table_candidates();

/// The table to read: `explicit_table` if not empty (it must exist), else $CHANFRAC_TABLE if set (it must
/// exist), else the first default candidate that exists. A UserError (exit 2) lists every place looked in,
/// each once, and ends with `hint` (how to make or pass a table).
std::filesystem::path resolve_table(const std::string& explicit_table, const std::string& hint);

}  // namespace chanfrac::cli
