// The companion-table search (companion_table.hpp).
#include "design/companion_table.hpp"

#include <exception>
#include <system_error>

#include "model/mesh.hpp"
#include "surrogate/table_io.hpp"

namespace chanfrac::design {

namespace fs = std::filesystem;

std::vector<fs::path> companion_table_candidates(const fs::path& table_file, const surrogate::Table& table,
                                                 const std::string& mesh) {
  std::vector<fs::path> out;
  if (mesh.empty() || table.axes.has_mesh(mesh)) return out;
  const std::string tag = surrogate::mesh_file_tag(mesh);
  out.push_back(surrogate::sibling_table(table_file, tag));
  const std::string stem = table_file.stem().string();
  for (const auto& catalogued : model::proppant_meshes()) {  // strip a "-<tag>" the file name ends with
    const std::string known(catalogued.label);
    std::string suffix(1, '-');  // appended: GCC 12's -Wrestrict misfires on "lit" + std::string&&
    suffix += surrogate::mesh_file_tag(known);
    if (stem.size() > suffix.size() && stem.ends_with(suffix)) {
      const fs::path base = table_file.parent_path() /
                            (stem.substr(0, stem.size() - suffix.size()) + table_file.extension().string());
      out.push_back(base);
      out.push_back(surrogate::sibling_table(base, tag));
    }
  }
  return out;
}

std::optional<fs::path> companion_table(const fs::path& table_file, const surrogate::Table& table,
                                        const std::string& mesh) {
  for (const fs::path& c : companion_table_candidates(table_file, table, mesh)) {
    std::error_code ec;
    if (c == table_file || !fs::exists(c, ec)) continue;
    try {
      if (surrogate::read_table(c).axes.has_mesh(mesh)) return c;
    } catch (const std::exception&) {
      continue;  // not a readable table: no hint from it
    }
  }
  return std::nullopt;
}

}  // namespace chanfrac::design
