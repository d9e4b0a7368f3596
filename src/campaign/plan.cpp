// Plan parsing (toml++) and validation; expansion into points. The sections' parsers and the checked
// TOML access are in plan_parse.hpp.
#include "campaign/plan.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "campaign/plan_parse.hpp"
#include "model/mesh.hpp"
#include "surrogate/table.hpp"

namespace chanfrac::campaign {

namespace pp = plan_parse;
using pp::Checker;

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

std::size_t Plan::conventional_point_count() const {
  return meshes.size() * concentration_kg_m2.size() * modulus_Pa.size() * conventional_tau.size() *
         seeds.size();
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
               "materials", "priority", "trim_table", "output_grid", "output_per_mesh", "grain_size",
               "max_memory_GB", "conventional"});

  Plan p;
  p.source = source;
  p.text = std::string(text);
  const toml::node& name_node = c.need(root, "", "name");
  p.name = c.string(name_node, "name");
  if (!pp::safe_name(p.name)) c.fail(name_node, "name", "may contain only letters, digits, '_', '-' and '.'");
  p.output = c.string(c.need(root, "", "output"), "output");
  p.store = c.string(c.need(root, "", "store"), "store");
  p.rock_model = c.string(c.need(root, "", "rock_model"), "rock_model");
  p.geometry = c.string(c.need(root, "", "geometry"), "geometry");

  pp::parse_axes(c, root, p);

  {
    const std::filesystem::path base = std::filesystem::path(source).parent_path();
    std::filesystem::path mat = "../materials/paper.mat";
    if (const toml::node* m = root.get("materials")) mat = c.string(*m, "materials");
    p.materials = mat.is_relative() ? base / mat : mat;
  }

  pp::parse_output_options(c, root, p);
  pp::parse_priority(c, root, p);
  if (const toml::node* conv = root.get("conventional")) {
    const toml::table& t = c.table(*conv, "conventional");
    c.only_keys(t, "conventional.", {"tau"});
    p.conventional_tau =
        c.increasing_list(c.need(t, "conventional.", "tau"), "conventional.tau", 0.0, tau_limit, true, "");
  }

  pp::parse_resolution(c, root, p);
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
  out.reserve(plan.point_count() + plan.conventional_point_count());
  std::set<std::string> keys;
  std::map<std::string, dem::ConfigValue> uniform = plan.resolution;
  uniform["cell.layout"] = std::string("uniform");
  for (const bool conventional : {false, true}) {
    for (const auto& m : plan.meshes) {
      for (double c : plan.concentration_kg_m2) {
        for (double e : plan.modulus_Pa) {
          for (double t : conventional ? plan.conventional_tau : plan.tau) {
            for (std::uint64_t s : plan.seeds) {
              PointSpec p{.mesh = m.label,
                          .d_min_m = m.d_min_m,
                          .d_max_m = m.d_max_m,
                          .concentration_kg_m2 = c,
                          .modulus_Pa = e,
                          .tau = t,
                          .seed = s,
                          .stages_Pa = plan.stages_Pa,
                          .resolution = conventional ? uniform : plan.resolution};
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
  }
  return out;
}

}  // namespace chanfrac::campaign
