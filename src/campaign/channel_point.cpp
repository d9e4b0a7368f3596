// Adapter PointSpec → dem::ChannelCellSpec → PointResult (channel_point.hpp).
#include "campaign/channel_point.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "dem_engine/material_file.hpp"
#include "dem_engine/resource_estimate.hpp"

namespace chanfrac::campaign {
namespace {

/// One resolution key: allowed range (lo, hi] and how it sets the spec.
struct Key {
  const char* name;
  double lo, hi;
  bool integer;
  std::function<void(dem::ChannelCellSpec&, double)> set;
};

const std::vector<Key>& keys() {
  static const std::vector<Key> k = {
      {"E_per_Ec", 0.0, 1e3, false, nullptr},  // handled with the point's E
      {"pillar_radius_mm", 0.0, 1e3, false, [](auto& s, double v) { s.pillar_radius = v * 1e-3; }},
      {"pillar_height_mm", 0.0, 1e3, false, [](auto& s, double v) { s.pillar_height = v * 1e-3; }},
      {"rock_radius_mm", 0.0, 100.0, false, [](auto& s, double v) { s.rock_radius = v * 1e-3; }},
      {"plate_layers", 1.0, 100.0, true, [](auto& s, double v) { s.plate_layers = static_cast<int>(v); }},
      {"fit_rock_to_cell", -1.0, 1.0, true, [](auto& s, double v) { s.fit_rock_to_cell = v != 0.0; }},
      {"bond_gap_ratio", -1e-300, 1.0, false, [](auto& s, double v) { s.bond_gap_ratio = v; }},
      {"damping", -1e-300, 0.99, false, [](auto& s, double v) { s.damping = v; }},
      {"servo_tolerance", 0.0, 0.5, false, [](auto& s, double v) { s.servo_tolerance = v; }},
      {"unbalanced_threshold", 0.0, 1.0, false, [](auto& s, double v) { s.unbalanced_threshold = v; }},
      {"max_steps_per_stage", 0.0, 1e12, true,
       [](auto& s, double v) { s.max_steps_per_stage = static_cast<std::size_t>(v); }},
      {"check_interval", 0.0, 1e9, true,
       [](auto& s, double v) { s.check_interval = static_cast<std::size_t>(v); }},
      {"servo_relaxation", 0.0, 1.0, false, [](auto& s, double v) { s.servo_relaxation = v; }},
      {"platen_max_speed_m_s", 0.0, 1e3, false, [](auto& s, double v) { s.platen_max_speed = v; }},
      {"density_scaling", -1.0, 1.0, true, [](auto& s, double v) { s.density_scaling = v != 0.0; }},
      {"timestep_safety", 0.0, 1.0, false, [](auto& s, double v) { s.timestep_safety = v; }},
      {"threads", -1.0, 256.0, true, [](auto& s, double v) { s.threads = static_cast<int>(v); }},
      {"pack_growth_stages", 0.0, 1e4, true,
       [](auto& s, double v) { s.pack_growth_stages = static_cast<int>(v); }},
      {"pack_relax_ratio", 0.0, 1.0, false, [](auto& s, double v) { s.pack_relax_ratio = v; }},
      {"pack_max_steps_per_stage", 0.0, 1e12, true,
       [](auto& s, double v) { s.pack_max_steps_per_stage = static_cast<std::size_t>(v); }},
      {"pack_max_final_steps", 0.0, 1e12, true,
       [](auto& s, double v) { s.pack_max_final_steps = static_cast<std::size_t>(v); }},
  };
  return k;
}

const Key* find_key(const std::string& name) {
  for (const Key& k : keys()) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

std::string key_list() {
  std::string out;
  for (const Key& k : keys()) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

/// Every point's channel cell within the plan's memory limit, before any point runs: an oversized input is
/// a configuration error of the plan (exit 2), never a point stored as failed.
void check_point_resources(const Plan& plan, const dem::Material& rock, const dem::Material& proppant) {
  const dem::ResourceLimits limits{.max_memory_bytes = plan.max_memory_GB * (1ULL << 30)};
  const std::string raise =
      fmt::format("max_memory_GB = ... in {} (now {:g})", plan.source, plan.max_memory_GB);
  for (const PointSpec& point : expand(plan)) {
    try {
      dem::check_resources(channel_cell_spec(point, rock, proppant, plan.source), limits, raise);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: point {}: {}", plan.source, point.key(), e.what()));
    }
  }
}

}  // namespace

const std::vector<std::string>& channel_resolution_keys() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Key& k : keys()) n.emplace_back(k.name);
    return n;
  }();
  return names;
}

void check_resolution(const std::map<std::string, double>& resolution, const std::string& source) {
  for (const auto& [name, v] : resolution) {
    const Key* k = find_key(name);
    if (k == nullptr) {
      throw std::invalid_argument(
          fmt::format("{}: resolution.{} is not a known key (known: {})", source, name, key_list()));
    }
    if (!(v > k->lo && v <= k->hi) || (k->integer && v != std::round(v))) {
      throw std::invalid_argument(
          fmt::format("{}: resolution.{} = {} is outside the allowed range ({}, {}]{}", source, name, v,
                      k->lo, k->hi, k->integer ? " (a whole number)" : ""));
    }
  }
  if (resolution.find("E_per_Ec") == resolution.end()) {
    throw std::invalid_argument(fmt::format(
        "{}: required key resolution.E_per_Ec is missing (the rock's macroscopic E over its contact modulus "
        "E_c, from the triaxial calibration; E_c = E / E_per_Ec)",
        source));
  }
}

double initial_pillar_height_m(const std::map<std::string, double>& resolution) {
  dem::ChannelCellSpec s;
  for (const auto& [name, v] : resolution) {
    const Key* k = find_key(name);
    if (k != nullptr && k->set) k->set(s, v);
  }
  return s.pillar_height;
}

dem::ChannelCellSpec channel_cell_spec(const PointSpec& point, const dem::Material& rock,
                                       const dem::Material& proppant, const std::string& source) {
  check_resolution(point.resolution, source);
  dem::ChannelCellSpec s;
  s.rock = rock;
  s.proppant = proppant;
  for (const auto& [name, v] : point.resolution) {
    const Key* k = find_key(name);
    if (k->set) k->set(s, v);
  }
  s.tau = point.tau;
  s.proppant_r_min = 0.5 * point.d_min_m;
  s.proppant_r_max = 0.5 * point.d_max_m;
  s.concentration = point.concentration_kg_m2;
  s.rock_contact_modulus = point.modulus_Pa / point.resolution.at("E_per_Ec");
  s.stages = point.stages_Pa;
  s.seed = point.seed;
  return s;
}

PointResult point_result(const dem::ChannelCellResult& r) {
  PointResult out;
  out.tau_actual = r.tau_actual;
  out.initial_bonds = static_cast<double>(r.initial_bonds);
  out.wall_seconds = r.wall_seconds;
  for (const dem::ChannelCellStage& st : r.stages) {
    StageRecord s;
    s.stress_Pa = st.target_stress;
    s.porosity = st.porosity;
    s.channel_aperture_m = st.channel_aperture;
    s.pillar_aperture_m = st.pillar_aperture;
    s.pillar_height_m = st.pillar_height;
    s.pillar_radius_m = st.pillar_radius;
    s.tensile_failures = static_cast<double>(st.tensile_failures);
    s.shear_failures = static_cast<double>(st.shear_failures);
    s.rock_tensile_failures = static_cast<double>(st.rock_tensile_failures);
    s.rock_shear_failures = static_cast<double>(st.rock_shear_failures);
    s.unbalanced_ratio = st.unbalanced_ratio;
    s.steps = static_cast<double>(st.steps);
    s.converged = st.converged;
    out.stages.push_back(s);
  }
  return out;
}

PointRunner channel_cell_runner(const Plan& plan) {
  check_resolution(plan.resolution, plan.source);
  std::vector<dem::Material> set;
  try {
    set = dem::load_materials(plan.materials.string());
  } catch (const std::exception& e) {
    throw std::invalid_argument(
        fmt::format("{}: materials = \"{}\": {}", plan.source, plan.materials.string(), e.what()));
  }
  const dem::Material rock = dem::find_material(set, "rock");
  const dem::Material proppant = dem::find_material(set, "proppant");
  const std::string source = plan.source;
  check_point_resources(plan, rock, proppant);
  return [rock, proppant, source](const PointSpec& point, const Progress& progress) -> PointResult {
    const dem::ChannelCellSpec spec = channel_cell_spec(point, rock, proppant, source);
    const double n = static_cast<double>(spec.stages.size());
    const auto cb = [&](const dem::ChannelCellProgress& p) {
      if (!progress) return;
      const double within = p.stage_done ? 1.0
                                         : std::min(1.0, static_cast<double>(p.stage_steps) /
                                                             static_cast<double>(spec.max_steps_per_stage));
      const bool setup = p.stage_done && p.done_stage != nullptr && p.done_stage->target_stress == 0.0;
      const double frac = setup ? 0.0 : (static_cast<double>(p.stage) + within) / n;
      progress(frac,
               fmt::format("stage {}/{} {:.1f} MPa", p.stage + 1, p.stage_count, p.target_stress * 1e-6));
    };
    const dem::ChannelCellResult r = dem::run_channel_cell(spec, cb);
    // The assembly reads a record shorter than the plan's stages as "the fracture closed" (Assembly::
    // closures): the channel cell's only early stop. Refuse anything else rather than mislabel it.
    const bool short_record = r.stages.size() < spec.stages.size();
    if (short_record != (r.closed_at_stress > 0.0)) {
      throw std::logic_error(fmt::format("point {}: {} of {} stages recorded but closed_at_stress = {} Pa",
                                         point.key(), r.stages.size(), spec.stages.size(),
                                         r.closed_at_stress));
    }
    return point_result(r);
  };
}

}  // namespace chanfrac::campaign
