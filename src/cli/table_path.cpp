// The response-table lookup order (table_path.hpp).
#include "cli/table_path.hpp"

#include <fmt/core.h>

#include <cstdlib>
#include <system_error>

#include "commands.hpp"

namespace chanfrac::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* default_table_name = "tables/default.h5";

/// `a` and `b` name the same file or would (the same normalised absolute path).
bool same_place(const fs::path& a, const fs::path& b) {
  std::error_code ec1, ec2;
  const fs::path ca = fs::weakly_canonical(a, ec1), cb = fs::weakly_canonical(b, ec2);
  return !ec1 && !ec2 ? ca == cb : a.lexically_normal() == b.lexically_normal();
}

}  // namespace

std::vector<TableCandidate> default_table_candidates() {
  std::vector<TableCandidate> out;
  const auto add = [&out](fs::path p, std::string why) {
    p = p.lexically_normal();
    for (const auto& c : out) {
      if (same_place(c.path, p)) return;
    }
    out.push_back({std::move(p), std::move(why)});
  };
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) add(exe.parent_path() / CHANFRAC_BIN_TO_DATA / default_table_name, "install");
  add(fs::path(CHANFRAC_SOURCE_DIR) / "data" / default_table_name, "source tree");
  return out;
}

fs::path resolve_table(const std::string& explicit_table, const std::string& hint) {
  if (!explicit_table.empty()) {
    if (!fs::exists(explicit_table)) {
      throw UserError{fmt::format("response table '{}' (--table) does not exist; {}", explicit_table, hint)};
    }
    return explicit_table;
  }
  if (const char* env = std::getenv("CHANFRAC_TABLE"); env != nullptr && *env != '\0') {
    if (!fs::exists(env)) {
      throw UserError{fmt::format("response table '{}' (CHANFRAC_TABLE) does not exist; {}", env, hint)};
    }
    return env;
  }
  std::string looked;
  for (const auto& c : default_table_candidates()) {
    if (fs::exists(c.path)) return c.path;
    looked += fmt::format("\n  {} ({})", c.path.string(), c.why);
  }
  throw UserError{fmt::format(
      "no response table found: no --table, CHANFRAC_TABLE not set, and none in:{}\n{}", looked, hint)};
}

}  // namespace chanfrac::cli
