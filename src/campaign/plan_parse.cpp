// The plan's section parsers (plan_parse.hpp).
#include "campaign/plan_parse.hpp"

#include <filesystem>

#include "campaign/cell_toml.hpp"
#include "campaign/stage_range.hpp"
#include "surrogate/table.hpp"

namespace chanfrac::campaign::plan_parse {

std::vector<MeshClass> parse_catalogue(const Checker& c, const toml::table& cat) {
  std::vector<MeshClass> out;
  for (auto&& [k, v] : cat) {
    const std::string label(k.str());
    const std::string key = "meshes.\"" + label + "\"";
    const toml::table& m = c.table(v, key);
    c.only_keys(m, key + ".", {"radius_min_mm", "radius_max_mm", "diameter_min_mm", "diameter_max_mm"});
    const bool by_radius = m.contains("radius_min_mm") || m.contains("radius_max_mm");
    const bool by_diameter = m.contains("diameter_min_mm") || m.contains("diameter_max_mm");
    if (by_radius == by_diameter) {
      c.fail(v, key, "must give either radius_min_mm/radius_max_mm or diameter_min_mm/diameter_max_mm");
    }
    const std::string lo_key = by_radius ? "radius_min_mm" : "diameter_min_mm";
    const std::string hi_key = by_radius ? "radius_max_mm" : "diameter_max_mm";
    const toml::node& lo_node = c.need(m, key + ".", lo_key);
    const toml::node& hi_node = c.need(m, key + ".", hi_key);
    const double lo = c.in_range(lo_node, key + "." + lo_key, 0.0, 10.0, false, "mm");
    const double hi = c.in_range(hi_node, key + "." + hi_key, 0.0, 10.0, false, "mm");
    if (!(hi > lo))
      c.fail(hi_node, key + "." + hi_key, fmt::format("must be greater than {} = {}", lo_key, lo));
    const double scale = (by_radius ? 2.0 : 1.0) * 1e-3;
    out.push_back(MeshClass{.label = label, .d_min_m = lo * scale, .d_max_m = hi * scale});
  }
  return out;
}

std::vector<MeshClass> check_catalogue(const Checker& c, const toml::table& root,
                                       std::vector<MeshClass> given, model::GrainSize reading) {
  const std::string why =
      fmt::format("the {} reading of the catalogue (model/mesh.hpp)", model::grain_size_name(reading));
  if (given.empty()) {
    for (const model::ProppantMesh& m : model::proppant_meshes()) {
      const auto d = model::dem_grain_diameters(m, reading);
      given.push_back(MeshClass{.label = std::string(m.label), .d_min_m = d.d_min_m, .d_max_m = d.d_max_m});
    }
    return given;
  }
  const toml::table& cat = *root.get("meshes")->as_table();
  for (const MeshClass& m : given) {
    const std::string key = "meshes.\"" + m.label + "\"";
    const toml::table& entry = *cat.get(m.label)->as_table();
    const char* lo_key = entry.contains("radius_min_mm") ? "radius_min_mm" : "diameter_min_mm";
    const toml::node& at = *entry.get(lo_key);
    if (!model::is_proppant_mesh(m.label)) {
      c.fail(at, key + "." + lo_key,
             fmt::format("belongs to a mesh that is not in the catalogue (known: {})",
                         model::proppant_mesh_labels()));
    }
    const auto d = model::dem_grain_diameters(model::proppant_mesh(m.label), reading);
    const auto off = [](double a, double b) { return std::abs(a - b) > 1e-9 * std::abs(b); };
    if (off(m.d_min_m, d.d_min_m) || off(m.d_max_m, d.d_max_m)) {
      c.fail(at, key + "." + lo_key,
             fmt::format(
                 "gives grain diameters {:.4g}-{:.4g} mm; {} gives {:.4g}-{:.4g} mm (drop [meshes] or set "
                 "grain_size)",
                 m.d_min_m * 1e3, m.d_max_m * 1e3, why, d.d_min_m * 1e3, d.d_max_m * 1e3));
    }
  }
  return given;
}

std::vector<MeshClass> parse_mesh_axis(const Checker& c, const toml::node& n,
                                       const std::vector<MeshClass>& catalogue) {
  const std::string key = "axes.mesh";
  if (!n.is_array() || n.as_array()->empty()) c.fail(n, key, "must be a non-empty array of mesh labels");
  const toml::array& a = *n.as_array();
  std::vector<MeshClass> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string ki = fmt::format("{}[{}]", key, i);
    const std::string label = c.string(a[i], ki);
    auto it = std::find_if(catalogue.begin(), catalogue.end(),
                           [&](const MeshClass& m) { return m.label == label; });
    if (it == catalogue.end()) {
      std::string list;
      for (const auto& m : catalogue) list += (list.empty() ? "" : ", ") + m.label;
      c.fail(a[i], ki,
             fmt::format("is not in the [meshes] catalogue (known: {})", list.empty() ? "none" : list));
    }
    if (!out.empty() && !(it->d_ave_m() > out.back().d_ave_m())) {
      c.fail(a[i], ki,
             fmt::format(
                 "has mean diameter {:.4g} mm, not greater than {}[{}] \"{}\" ({:.4g} mm); list meshes from "
                 "fine to coarse",
                 it->d_ave_m() * 1e3, key, i - 1, out.back().label, out.back().d_ave_m() * 1e3));
    }
    out.push_back(*it);
  }
  return out;
}

std::vector<double> parse_stages_MPa(const Checker& c, const toml::node& n) {
  const std::string key = "axes.stress_MPa";
  if (n.is_array()) return c.increasing_list(n, key, 0.0, max_stage_MPa, false, "MPa");
  if (!n.is_table()) c.fail(n, key, "must be an array of stresses or a table {start, step, max}");
  const toml::table& t = *n.as_table();
  c.only_keys(t, key + ".", {"start", "step", "max"});
  const double start =
      c.in_range(c.need(t, key + ".", "start"), key + ".start", 0.0, max_stage_MPa, false, "MPa");
  const double step =
      c.in_range(c.need(t, key + ".", "step"), key + ".step", 0.0, max_stage_MPa, false, "MPa");
  const toml::node& max_node = c.need(t, key + ".", "max");
  const double max = c.in_range(max_node, key + ".max", 0.0, max_stage_MPa, false, "MPa");
  try {
    return expand_stage_range(start, step, max, key);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}:{}: {}", c.source(), n.source().begin.line, e.what()));
  }
}

std::vector<std::uint64_t> parse_seeds(const Checker& c, const toml::node& n) {
  const std::string key = "axes.seeds";
  std::vector<std::uint64_t> out;
  if (n.is_integer()) {
    const auto count = *n.value<std::int64_t>();
    if (count < 1 || count > 1000) c.fail(n, key, "is outside the allowed range [1, 1000] (a seed count)");
    for (std::int64_t s = 1; s <= count; ++s) out.push_back(static_cast<std::uint64_t>(s));
    return out;
  }
  if (!n.is_array() || n.as_array()->empty()) {
    c.fail(n, key, "must be a seed count (integer) or a non-empty array of integer seeds");
  }
  const toml::array& a = *n.as_array();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string ki = fmt::format("{}[{}]", key, i);
    if (!a[i].is_integer() || *a[i].value<std::int64_t>() < 0) c.fail(a[i], ki, "must be an integer >= 0");
    const auto s = static_cast<std::uint64_t>(*a[i].value<std::int64_t>());
    if (std::find(out.begin(), out.end(), s) != out.end())
      c.fail(a[i], ki, "is repeated (seeds must be unique)");
    out.push_back(s);
  }
  return out;
}

bool safe_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
           ch == '-' || ch == '.';
  });
}

void parse_axes(const Checker& c, const toml::table& root, Plan& p) {
  if (const toml::node* n = root.get("grain_size")) {
    try {
      p.grain_size = model::grain_size_from_name(c.string(*n, "grain_size"));
    } catch (const std::invalid_argument& e) {
      c.fail(*n, "grain_size", e.what());
    }
  }
  const toml::node* meshes = root.get("meshes");
  const auto catalogue = check_catalogue(
      c, root, meshes ? parse_catalogue(c, c.table(*meshes, "meshes")) : std::vector<MeshClass>{},
      p.grain_size);
  const toml::table& axes = c.table(c.need(root, "", "axes"), "axes");
  c.only_keys(axes, "axes.", {"mesh", "concentration_kg_m2", "modulus_GPa", "tau", "stress_MPa", "seeds"});
  p.meshes = parse_mesh_axis(c, c.need(axes, "axes.", "mesh"), catalogue);
  p.concentration_kg_m2 =
      c.increasing_list(c.need(axes, "axes.", "concentration_kg_m2"), "axes.concentration_kg_m2", 0.0,
                        max_concentration_kg_m2, false, "kg/m^2");
  for (double e : c.increasing_list(c.need(axes, "axes.", "modulus_GPa"), "axes.modulus_GPa", 0.0,
                                    max_modulus_GPa, false, "GPa")) {
    p.modulus_Pa.push_back(e * 1e9);
  }
  p.tau = c.increasing_list(c.need(axes, "axes.", "tau"), "axes.tau", 0.0, tau_limit, true, "");
  for (double s : parse_stages_MPa(c, c.need(axes, "axes.", "stress_MPa"))) p.stages_Pa.push_back(s * 1e6);
  p.seeds = parse_seeds(c, c.need(axes, "axes.", "seeds"));
}

void parse_output_options(const Checker& c, const toml::table& root, Plan& p) {
  if (const toml::node* n = root.get("max_memory_GB"))
    p.max_memory_GB = c.in_range(*n, "max_memory_GB", 0.0, 1e6, false, "GB");
  if (const toml::node* n = root.get("trim_table")) {
    if (!n->is_boolean()) c.fail(*n, "trim_table", "must be true or false");
    p.trim_table = *n->value<bool>();
  }
  if (const toml::node* n = root.get("output_grid")) {
    if (!p.trim_table)
      c.fail(*n, "output_grid", "needs trim_table = true (otherwise output is the full grid)");
    p.output_grid = c.string(*n, "output_grid");
  }
  if (const toml::node* n = root.get("output_per_mesh")) {
    if (!p.trim_table) c.fail(*n, "output_per_mesh", "needs trim_table = true (per-mesh tables are trimmed)");
    p.output_per_mesh = c.string(*n, "output_per_mesh");
    // One form, so `chanfrac design` can find the file beside the table it was given (T.h5 -> T-20-40.h5).
    const std::filesystem::path want = surrogate::sibling_table(p.output, "{mesh}");
    if (std::filesystem::path(p.output_per_mesh) != want) {
      c.fail(*n, "output_per_mesh",
             fmt::format("must be \"{}\" (the output's name with -{{mesh}} added; {{mesh}} is the label with "
                         "'/' as '-')",
                         want.string()));
    }
  }
}

void parse_priority(const Checker& c, const toml::table& root, Plan& p) {
  if (const toml::node* pr = root.get("priority")) {
    if (!pr->is_array_of_tables()) c.fail(*pr, "priority", "must be an array of tables ([[priority]])");
    const toml::array& arr = *pr->as_array();
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const std::string key = fmt::format("priority[{}]", i);
      const toml::table& t = *arr[i].as_table();
      c.only_keys(t, key + ".", {"mesh", "concentration_kg_m2", "modulus_GPa", "tau"});
      Plan::Priority q;
      const auto on_axis = [&](const toml::node& n, const std::string& k, double v,
                               const std::vector<double>& axis, double scale) {
        for (double a : axis) {
          if (std::abs(a - v * scale) <= 1e-12 * std::abs(a)) return a;
        }
        c.fail(n, k, "is not a value of the corresponding axis");
      };
      if (const toml::node* n = t.get("mesh")) {
        if (!n->is_array()) c.fail(*n, key + ".mesh", "must be an array of mesh labels");
        for (std::size_t j = 0; j < n->as_array()->size(); ++j) {
          const toml::node& e = (*n->as_array())[j];
          const std::string kj = fmt::format("{}.mesh[{}]", key, j);
          const std::string label = c.string(e, kj);
          if (std::none_of(p.meshes.begin(), p.meshes.end(),
                           [&](const MeshClass& m) { return m.label == label; })) {
            c.fail(e, kj, "is not on axes.mesh");
          }
          q.mesh.push_back(label);
        }
      }
      const auto list = [&](const char* name, const std::vector<double>& axis, double scale,
                            std::vector<double>& out) {
        const toml::node* n = t.get(name);
        if (n == nullptr) return;
        const std::string k = key + "." + name;
        if (!n->is_array()) c.fail(*n, k, "must be an array of numbers");
        for (std::size_t j = 0; j < n->as_array()->size(); ++j) {
          const toml::node& e = (*n->as_array())[j];
          const std::string kj = fmt::format("{}[{}]", k, j);
          out.push_back(on_axis(e, kj, c.number(e, kj), axis, scale));
        }
      };
      list("concentration_kg_m2", p.concentration_kg_m2, 1.0, q.concentration_kg_m2);
      list("modulus_GPa", p.modulus_Pa, 1e9, q.modulus_Pa);
      list("tau", p.tau, 1.0, q.tau);
      p.priority.push_back(std::move(q));
    }
  }
}

void parse_resolution(const Checker& c, const toml::table& root, Plan& p) {
  if (const toml::node* res = root.get("resolution")) {
    // Channel-cell keys (old names included) are checked here, with their line; the channel-cell
    // runner rejects any other key (channel_point.hpp), test runners take keys of their own.
    dem::ChannelCellConfig scratch;
    for (CellEntry& e : flatten_cell_toml(c.table(*res, "resolution"), c.source(), "")) {
      if (dem::find_channel_cell_key(e.name) != nullptr ||
          dem::find_renamed_channel_cell_key(e.name) != nullptr) {
        try {
          dem::apply_channel_cell_key(scratch, e.name, e.value, dem::CellReader::campaign);
        } catch (const std::invalid_argument& err) {
          throw std::invalid_argument(fmt::format("{}:{}: resolution.{}", c.source(), e.line, err.what()));
        }
      }
      p.resolution[e.name] = std::move(e.value);
    }
    try {
      dem::check_channel_cell_keys(scratch);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(
          fmt::format("{}:{}: resolution: {}", c.source(), res->source().begin.line, err.what()));
    }
  }
}

}  // namespace chanfrac::campaign::plan_parse
