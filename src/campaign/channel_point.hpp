#pragma once
// The production PointRunner: one campaign point as a channel-cell DEM run (DESIGN.md §5, paper Fig. 3).
// It maps a PointSpec (mesh diameters, concentration, E, τ, seed, stages, resolution map) onto
// dem::ChannelCellSpec and the scenario's per-stage measurements onto StageRecords.
//
// The plan's [resolution] keys are the channel-cell config keys (dem_engine/channel_cell_config.hpp,
// the same names as in `chanfrac dem cell` configs, e.g. [resolution.rock] radius_mm = 0.5), except
// those a campaign sets from its plan (the axes, seeds and material file: CellKeyScope::cell_only).
// rock.E_per_Ec is required: the rock's contact modulus is E_c = E / E_per_Ec for the point's E (the
// triaxial calibration, DESIGN.md §5), and the rock bond modulus is scaled by the same factor. An
// unknown, renamed or misplaced key is an error naming the plan file and the key. Materials (rock,
// proppant) come from the plan's material file (Plan::materials, paper Tables 1 and 2).
// Stage records: σ_k, the pillar void fraction, w_f, aperture at the pillar, pillar height and radius,
// cumulative proppant-bond tensile and shear failures, unbalanced ratio, steps, converged.
#include <map>
#include <string>
#include <vector>

#include "campaign/cost.hpp"
#include "campaign/plan.hpp"
#include "campaign/point.hpp"
#include "dem_engine/channel_cell_config.hpp"
#include "dem_engine/material.hpp"
#include "dem_engine/scenario_channel_cell.hpp"

namespace chanfrac::campaign {

/// Initial pillar height h0 [m] of the channel cells a plan's resolution settings build: the channel
/// cell's default (dem_engine) unless resolution cell.pillar_height_mm sets it. Written into the table.
double initial_pillar_height_m(const std::map<std::string, dem::ConfigValue>& resolution);

/// Throws std::invalid_argument "<source>: resolution.<key> ..." for an unknown, renamed or axis key,
/// a missing rock.E_per_Ec or a value outside its range (checked again by dem::validate when the
/// point runs).
void check_resolution(const std::map<std::string, dem::ConfigValue>& resolution, const std::string& source);

/// The channel-cell spec of one point (rock E_c from the target E via E_per_Ec).
dem::ChannelCellSpec channel_cell_spec(const PointSpec& point, const dem::Material& rock,
                                       const dem::Material& proppant, const std::string& source);

/// Map a scenario result onto the campaign's PointResult (spec left empty; the runner fills it).
PointResult point_result(const dem::ChannelCellResult& r);

/// The particle count of a point's channel cell, the cost model's proxy for points of a mesh (or c, τ)
/// with no stored timing (cost.hpp): dem::estimate_channel_cell's particles (the pillar's proppant grains,
/// c × pillar area / mean grain mass, plus rock spheres where the rock is made of them; a conventional
/// layer has the channel cell's proppant mass). Reads the plan's material file; throws
/// std::invalid_argument naming the plan where channel_cell_runner would.
ParticleCount particle_count_proxy(const Plan& plan);

/// The cost model of a plan's points (cost.hpp) with particle_count_proxy as its particle count, or
/// without one when the plan cannot give it (its materials or resolution; `why_not`, if given, says why).
CostModel plan_cost_model(const Plan& plan, std::string* why_not = nullptr);

/// The runner `chanfrac campaign run` uses: checks the plan's resolution keys and loads its material
/// file once (both throw std::invalid_argument naming the plan file). Thread-safe: each call builds
/// its own scenario.
PointRunner channel_cell_runner(const Plan& plan);

}  // namespace chanfrac::campaign
