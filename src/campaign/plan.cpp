// Plan parsing (toml++) and validation; expansion into points.
#include "campaign/plan.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "campaign/cell_toml.hpp"
#include "model/mesh.hpp"
#include "surrogate/table.hpp"

namespace chanfrac::campaign {
namespace {

/// Error reporting with file:line and the offending key and value.
class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::node& at, const std::string& key, const std::string& problem) const {
    throw std::invalid_argument(
        fmt::format("{}:{}: {} = {} {}", source_, at.source().begin.line, key, show(at), problem));
  }
  [[noreturn]] void fail_missing(const toml::node& table, const std::string& key) const {
    throw std::invalid_argument(
        fmt::format("{}:{}: required key {} is missing", source_, table.source().begin.line, key));
  }

  /// Reject keys outside `allowed` (typos would otherwise be silently ignored).
  void only_keys(const toml::table& t, const std::string& prefix,
                 std::initializer_list<std::string_view> allowed) const {
    for (auto&& [k, v] : t) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(v, prefix + std::string(k.str()), fmt::format("is not a known key (allowed: {})", list));
      }
    }
  }

  const toml::node& need(const toml::table& t, const std::string& prefix, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) fail_missing(t, prefix + std::string(key));
    return *n;
  }

  const toml::table& table(const toml::node& n, const std::string& key) const {
    if (!n.is_table()) fail(n, key, "must be a table");
    return *n.as_table();
  }

  std::string string(const toml::node& n, const std::string& key, bool allow_empty = false) const {
    if (!n.is_string()) fail(n, key, "must be a string");
    std::string s = *n.value<std::string>();
    if (!allow_empty && s.empty()) fail(n, key, "must not be empty");
    return s;
  }

  double number(const toml::node& n, const std::string& key) const {
    if (!n.is_number()) fail(n, key, "must be a number");
    const double v = *n.value<double>();
    if (!std::isfinite(v)) fail(n, key, "must be finite");
    return v;
  }

  /// A number in (lo, hi] (or (lo, hi) when hi_open).
  double in_range(const toml::node& n, const std::string& key, double lo, double hi, bool hi_open,
                  std::string_view unit) const {
    const double v = number(n, key);
    if (!(v > lo) || (hi_open ? !(v < hi) : !(v <= hi))) {
      std::string range = fmt::format("({:.6g}, {:.6g}{}", lo, hi, hi_open ? ")" : "]");
      if (!unit.empty()) range.append(" ").append(unit);
      fail(n, key, "is outside the allowed range " + range);
    }
    return v;
  }

  /// A non-empty, strictly increasing list of numbers in (lo, hi] / (lo, hi).
  std::vector<double> increasing_list(const toml::node& n, const std::string& key, double lo, double hi,
                                      bool hi_open, std::string_view unit) const {
    if (!n.is_array()) fail(n, key, "must be an array of numbers");
    const toml::array& a = *n.as_array();
    if (a.empty()) fail(n, key, "must not be empty");
    std::vector<double> out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string ki = fmt::format("{}[{}]", key, i);
      const double v = in_range(a[i], ki, lo, hi, hi_open, unit);
      if (!out.empty() && !(v > out.back())) {
        fail(a[i], ki,
             fmt::format("is not greater than {}[{}] = {} (values must be strictly increasing)", key, i - 1,
                         out.back()));
      }
      out.push_back(v);
    }
    return out;
  }

  static std::string show(const toml::node& n) {
    std::string s;
    if (n.is_number()) {
      s = fmt::format("{}", *n.value<double>());
    } else if (n.is_string()) {
      s = fmt::format("\"{}\"", *n.value<std::string>());
    } else {
      std::ostringstream os;
      n.visit([&os](auto&& v) { os << v; });
      s = os.str();
    }
    if (s.size() > 80) s = s.substr(0, 77) + "...";
    return s;
  }

 private:
  std::string source_;
};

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

/// Each [meshes] entry must be a catalogue mesh (model/mesh.hpp) whose grains are those of the plan's
/// grain_size reading; without a [meshes] table the catalogue under the reading is the plan's catalogue.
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
  if (max < start) c.fail(max_node, key + ".max", fmt::format("is below start = {}", start));
  // A small tolerance so that e.g. start 2.5, step 2.5, max 60 includes 60 despite rounding.
  const double count = std::floor((max - start) / step + 1e-9) + 1.0;
  if (count > 10000.0) c.fail(n, key, fmt::format("gives {} stages (at most 10000 allowed)", count));
  const auto n_stages = static_cast<std::size_t>(count);
  std::vector<double> out;
  for (std::size_t i = 0; i < n_stages; ++i) {
    const double v = start + static_cast<double>(i) * step;
    out.push_back(i + 1 == n_stages && v > max ? max : v);
  }
  return out;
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

}  // namespace

bool Plan::Priority::matches(const PointSpec& p) const {
  const auto in = [](const auto& list, const auto& v) {
    return list.empty() || std::find(list.begin(), list.end(), v) != list.end();
  };
  return in(mesh, p.mesh) && in(concentration_kg_m2, p.concentration_kg_m2) && in(modulus_Pa, p.modulus_Pa) &&
         in(tau, p.tau);
}

std::filesystem::path Plan::per_mesh_file(const std::string& mesh_label) const {
  const std::string label = surrogate::mesh_file_tag(mesh_label);
  std::string out = output_per_mesh;
  for (std::size_t at = out.find("{mesh}"); at != std::string::npos;
       at = out.find("{mesh}", at + label.size())) {
    out.replace(at, 6, label);
  }
  return out;
}

std::size_t Plan::priority_rank(const PointSpec& p) const {
  for (std::size_t i = 0; i < priority.size(); ++i) {
    if (priority[i].matches(p)) return i;
  }
  return priority.size();
}

std::size_t Plan::point_count() const {
  return meshes.size() * concentration_kg_m2.size() * modulus_Pa.size() * tau.size() * seeds.size();
}

Plan parse_plan(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(
        fmt::format("{}:{}:{}: {}", source, e.source().begin.line, e.source().begin.column, e.description()));
  }
  const Checker c(source);
  c.only_keys(root, "",
              {"name", "output", "store", "rock_model", "geometry", "meshes", "axes", "resolution",
               "materials", "priority", "trim_table", "output_grid", "output_per_mesh", "grain_size"});

  Plan p;
  p.source = source;
  p.text = std::string(text);
  const toml::node& name_node = c.need(root, "", "name");
  p.name = c.string(name_node, "name");
  if (!safe_name(p.name)) c.fail(name_node, "name", "may contain only letters, digits, '_', '-' and '.'");
  p.output = c.string(c.need(root, "", "output"), "output");
  p.store = c.string(c.need(root, "", "store"), "store");
  p.rock_model = c.string(c.need(root, "", "rock_model"), "rock_model");
  p.geometry = c.string(c.need(root, "", "geometry"), "geometry");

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

  {
    const std::filesystem::path base = std::filesystem::path(source).parent_path();
    std::filesystem::path mat = "../materials/paper.mat";
    if (const toml::node* m = root.get("materials")) mat = c.string(*m, "materials");
    p.materials = mat.is_relative() ? base / mat : mat;
  }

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

  if (const toml::node* res = root.get("resolution")) {
    // Channel-cell keys (old names included) are checked here, with their line; the channel-cell
    // runner rejects any other key (channel_point.hpp), test runners take keys of their own.
    dem::ChannelCellConfig scratch;
    for (CellEntry& e : flatten_cell_toml(c.table(*res, "resolution"), source, "")) {
      if (dem::find_channel_cell_key(e.name) != nullptr ||
          dem::find_renamed_channel_cell_key(e.name) != nullptr) {
        try {
          dem::apply_channel_cell_key(scratch, e.name, e.value, dem::CellReader::campaign);
        } catch (const std::invalid_argument& err) {
          throw std::invalid_argument(fmt::format("{}:{}: resolution.{}", source, e.line, err.what()));
        }
      }
      p.resolution[e.name] = std::move(e.value);
    }
    try {
      dem::check_channel_cell_keys(scratch);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(
          fmt::format("{}:{}: resolution: {}", source, res->source().begin.line, err.what()));
    }
  }
  return p;
}

Plan load_plan(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument(fmt::format("cannot read plan file {}", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_plan(text.str(), file.string());
}

std::vector<PointSpec> expand(const Plan& plan) {
  std::vector<PointSpec> out;
  out.reserve(plan.point_count());
  std::set<std::string> keys;
  for (const auto& m : plan.meshes) {
    for (double c : plan.concentration_kg_m2) {
      for (double e : plan.modulus_Pa) {
        for (double t : plan.tau) {
          for (std::uint64_t s : plan.seeds) {
            PointSpec p{.mesh = m.label,
                        .d_min_m = m.d_min_m,
                        .d_max_m = m.d_max_m,
                        .concentration_kg_m2 = c,
                        .modulus_Pa = e,
                        .tau = t,
                        .seed = s,
                        .stages_Pa = plan.stages_Pa,
                        .resolution = plan.resolution};
            if (!keys.insert(p.key()).second) {
              throw std::invalid_argument(fmt::format(
                  "{}: two points share the key {} (mesh labels or axis values too close to tell apart)",
                  plan.source, p.key()));
            }
            out.push_back(std::move(p));
          }
        }
      }
    }
  }
  return out;
}

}  // namespace chanfrac::campaign
