// Adapter PointSpec → dem::ChannelCellSpec → PointResult (channel_point.hpp).
#include "campaign/channel_point.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem_engine/material_file.hpp"
#include "dem_engine/resource_estimate.hpp"

namespace chanfrac::campaign {

namespace {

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

void check_resolution(const std::map<std::string, dem::ConfigValue>& resolution, const std::string& source) {
  dem::ChannelCellConfig scratch;
  for (const auto& [name, v] : resolution) {
    try {
      dem::apply_channel_cell_key(scratch, name, v, dem::CellReader::campaign);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: resolution.{}", source, e.what()));
    }
  }
  try {
    dem::check_channel_cell_keys(scratch);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: resolution: {}", source, e.what()));
  }
  // The half-space rock's E is the point's modulus itself (no E_c calibration, docs/rock-face.md).
  if (scratch.spec.rock_model != dem::RockModel::kHalfSpace &&
      resolution.find("rock.E_per_Ec") == resolution.end()) {
    throw std::invalid_argument(fmt::format(
        "{}: required key resolution.rock.E_per_Ec is missing (the rock's macroscopic E over its contact "
        "modulus E_c, from the triaxial calibration; E_c = E / E_per_Ec)",
        source));
  }
}

double initial_pillar_height_m(const std::map<std::string, dem::ConfigValue>& resolution) {
  dem::ChannelCellConfig c;
  for (const auto& [name, v] : resolution) {
    if (dem::find_channel_cell_key(name) != nullptr)
      dem::apply_channel_cell_key(c, name, v, dem::CellReader::campaign);
  }
  return c.spec.pillar_height;
}

dem::ChannelCellSpec channel_cell_spec(const PointSpec& point, const dem::Material& rock,
                                       const dem::Material& proppant, const std::string& source) {
  check_resolution(point.resolution, source);
  dem::ChannelCellConfig c;
  for (const auto& [name, v] : point.resolution)
    dem::apply_channel_cell_key(c, name, v, dem::CellReader::campaign);
  // The point's coordinates, set in SI as the plan gives them (the keys' edge units would round).
  c.spec.rock = rock;
  c.spec.proppant = proppant;
  c.spec.tau = point.tau;
  c.spec.proppant_r_min = 0.5 * point.d_min_m;
  c.spec.proppant_r_max = 0.5 * point.d_max_m;
  c.spec.concentration = point.concentration_kg_m2;
  c.rock_modulus = point.modulus_Pa;
  c.spec.stages = point.stages_Pa;
  c.spec.seed = point.seed;
  return dem::finish_channel_cell(c);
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

namespace {

struct PlanMaterials {
  dem::Material rock, proppant;
};

/// The plan's resolution checked and its material file read (rock, proppant), errors naming the plan.
PlanMaterials plan_materials(const Plan& plan) {
  check_resolution(plan.resolution, plan.source);
  std::vector<dem::Material> set;
  try {
    set = dem::load_materials(plan.materials.string());
  } catch (const std::exception& e) {
    throw std::invalid_argument(
        fmt::format("{}: materials = \"{}\": {}", plan.source, plan.materials.string(), e.what()));
  }
  return {dem::find_material(set, "rock"), dem::find_material(set, "proppant")};
}

}  // namespace

ParticleCount particle_count_proxy(const Plan& plan) {
  const PlanMaterials m = plan_materials(plan);
  return [m, source = plan.source](const PointSpec& point) {
    return dem::estimate_channel_cell(channel_cell_spec(point, m.rock, m.proppant, source)).particles();
  };
}

CostModel plan_cost_model(const Plan& plan, std::string* why_not) {
  try {
    return CostModel(particle_count_proxy(plan));
  } catch (const std::exception& e) {
    if (why_not != nullptr) *why_not = e.what();
    return {};
  }
}

PointRunner channel_cell_runner(const Plan& plan) {
  const PlanMaterials m = plan_materials(plan);
  const dem::Material rock = m.rock, proppant = m.proppant;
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
