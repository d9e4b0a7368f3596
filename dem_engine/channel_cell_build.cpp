// Channel cell: Eq. 5 cell side and τ, lattice rounding, spec validation, and the bonded rock plates.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "dem_engine/cell_geometry.hpp"
#include "dem_engine/channel_cell_internal.hpp"
#include "dem_engine/require.hpp"
#include "dem_engine/specimen.hpp"

namespace chanfrac::dem {
namespace channel_cell {

void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("channel cell", field, value, range);
}

void add_plate(World& world, const ChannelCellSpec& spec, Cell& c, double z_lo, double z_hi, bool face_up,
               std::size_t wall) {
  const double R = spec.rock_radius;
  BccBoxSpec bs;
  bs.radius = R;
  const double shift = -0.25 * c.a;  // corner rows on x, y = ±l/2 and on the centre lines
  bs.box.lo = {-0.5 * c.l + shift, -0.5 * c.l + shift, z_lo};
  bs.box.hi = {0.5 * c.l + shift, 0.5 * c.l + shift, z_hi};
  bs.periodic_x = true;
  bs.periodic_y = true;
  bs.seed = spec.seed;
  const SphereSet set = bcc_box(bs);
  const std::size_t first = add_spheres(world, set, kRock, kFlagNone);
  ParticleState& p = world.particles();
  const double z_first = z_lo + R;
  const int last = spec.plate_layers - 1;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const std::size_t i = first + k;
    const auto layer = static_cast<int>(std::lround((p.z[i] - z_first) / (0.5 * c.a)));
    const int back = face_up ? 0 : last;
    const int face = face_up ? last : 0;
    if (layer == back && !face_up && spec.backing == PlateBacking::kPressure) {
      c.top_back.push_back(i);  // loaded by load_stage, not glued
    } else if (layer == back) {
      p.flags[i] = static_cast<std::uint8_t>(p.flags[i] | kFlagDriven);
      p.driver[i] = static_cast<std::int32_t>(wall);
    } else if (layer == face) {
      p.flags[i] = static_cast<std::uint8_t>(p.flags[i] | kFlagTracked);
      (face_up ? c.bottom_surface : c.top_surface).push_back(i);
    }
  }
  world.invalidate_neighbours();
}

}  // namespace channel_cell

using channel_cell::bad;

double channel_cell_side_nominal(double tau, double pillar_radius) {
  if (!(tau > 0.0) || tau > kTauMax * (1.0 + 1e-12)) bad("tau", tau, "in (0, pi/(4 - pi) = 3.66]");
  if (!(pillar_radius > 0.0)) bad("pillar_radius", pillar_radius, "> 0 m");
  return pillar_radius / r_over_l_from_tau(tau);
}

double channel_cell_tau(double cell_side, double pillar_radius) {
  if (!(pillar_radius > 0.0)) bad("pillar_radius", pillar_radius, "> 0 m");
  if (!(cell_side >= 2.0 * pillar_radius * (1.0 - 1e-12)))
    bad("cell_side", cell_side, ">= 2 x pillar radius");
  return tau_from_r_over_l(pillar_radius / cell_side);
}

NominalCell channel_cell_nominal(const ChannelCellSpec& s) {
  if (s.geometry == CellGeometry::kFixedRadius) {
    return {.side = channel_cell_side_nominal(s.tau, s.pillar_radius), .pillar_radius = s.pillar_radius};
  }
  if (!(s.tau > 0.0) || s.tau > kTauMax * (1.0 + 1e-12)) bad("tau", s.tau, "in (0, pi/(4 - pi) = 3.66]");
  if (!(s.cell_side > 0.0) || !std::isfinite(s.cell_side))
    bad("cell_side", s.cell_side, "> 0 m (geometry fixed-side)");
  return {.side = s.cell_side, .pillar_radius = pillar_radius_from_side(s.tau, s.cell_side)};
}

double uniform_layer_areal_mass(const ChannelCellSpec& s) {
  if (s.layer_areal_mass > 0.0) return s.layer_areal_mass;
  return s.concentration * s.tau / (1.0 + s.tau);
}

double uniform_layer_height(const ChannelCellSpec& s) {
  return uniform_layer_areal_mass(s) * s.pillar_height / s.concentration;
}

namespace channel_cell {

double lattice_cell_side(double nominal_side, double pillar_radius, double rock_radius) {
  const double a = bcc_lattice_constant(rock_radius);
  double l = bcc_periodic_extent(nominal_side, rock_radius);
  while (l < 2.0 * pillar_radius * (1.0 - 1e-12)) l += a;
  return l;
}

double fitted_rock_radius(double nominal_side, double rock_radius) {
  const double a = bcc_lattice_constant(rock_radius);
  const double n = std::max(2.0, std::round(nominal_side / a));
  return nominal_side * std::sqrt(3.0) / (4.0 * n);
}

}  // namespace channel_cell

double channel_cell_side(double tau, double pillar_radius, double rock_radius) {
  return channel_cell::lattice_cell_side(channel_cell_side_nominal(tau, pillar_radius), pillar_radius,
                                         rock_radius);
}

void validate(const ChannelCellSpec& s) {
  (void)channel_cell_nominal(s);
  if (!(s.pillar_height > 0.0)) bad("pillar_height", s.pillar_height, "> 0 m");
  if (!(s.proppant_r_min > 0.0)) bad("proppant_r_min", s.proppant_r_min, "> 0 m");
  if (!(s.proppant_r_max >= s.proppant_r_min)) bad("proppant_r_max", s.proppant_r_max, ">= proppant_r_min");
  if (!(s.proppant_r_max < 0.5 * s.pillar_height))
    bad("proppant_r_max", s.proppant_r_max, "< pillar_height / 2");
  if (!(s.concentration > 0.0)) bad("concentration", s.concentration, "> 0 kg/m2");
  if (!(s.bond_gap_ratio >= 0.0) || s.bond_gap_ratio > 1.0)
    bad("bond_gap_ratio", s.bond_gap_ratio, "in [0, 1]");
  if (!(s.rock_contact_modulus >= 0.0) || !std::isfinite(s.rock_contact_modulus)) {
    bad("rock_contact_modulus", s.rock_contact_modulus, ">= 0 Pa (0 = the material's value)");
  }
  if (!(s.rock_radius > 0.0)) bad("rock_radius", s.rock_radius, "> 0 m");
  if (s.plate_layers < 2 || s.plate_layers > 100) bad("plate_layers", s.plate_layers, "in [2, 100]");
  if (s.backing == PlateBacking::kPressure && s.rock_model == RockModel::kHalfSpace) {
    throw std::invalid_argument(
        "channel cell: backing = pressure needs the bonded-particles rock (the half-space has no plate)");
  }
  if (s.stages.empty()) bad("stages (count)", 0.0, "at least one stage");
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    if (!(s.stages[k] > 0.0) || !std::isfinite(s.stages[k]))
      bad("stages[" + std::to_string(k) + "]", s.stages[k], "> 0 Pa");
    if (k > 0 && !(s.stages[k] > s.stages[k - 1])) {
      bad("stages[" + std::to_string(k) + "]", s.stages[k], "> the previous stage (strictly increasing)");
    }
  }
  if (!(s.servo_tolerance > 0.0) || s.servo_tolerance >= 1.0)
    bad("servo_tolerance", s.servo_tolerance, "in (0, 1)");
  if (!(s.unbalanced_threshold > 0.0)) bad("unbalanced_threshold", s.unbalanced_threshold, "> 0");
  if (s.max_steps_per_stage < 1) bad("max_steps_per_stage", 0.0, ">= 1");
  if (s.check_interval < 1) bad("check_interval", 0.0, ">= 1");
  if (!(s.servo_relaxation > 0.0) || s.servo_relaxation > 1.0)
    bad("servo_relaxation", s.servo_relaxation, "in (0, 1]");
  if (!(s.platen_max_speed > 0.0)) bad("platen_max_speed", s.platen_max_speed, "> 0 m/s");
  if (!(s.platen_max_travel >= 0.0) || s.platen_max_travel >= 1.0)
    bad("platen_max_travel", s.platen_max_travel, "in [0, 1) mean proppant radii per step");
  if (!(s.damping >= 0.0) || s.damping >= 1.0) bad("damping", s.damping, "in [0, 1)");
  if (!(s.timestep_safety > 0.0) || s.timestep_safety > 1.0)
    bad("timestep_safety", s.timestep_safety, "in (0, 1]");
  if (s.threads < 0) bad("threads", s.threads, ">= 0");
  if (s.proppant.name.empty() && s.proppant.contact_modulus == 0.0)
    bad("proppant.contact_modulus", 0.0, "set (material not given)");
  if (s.rock.name.empty() && s.rock.contact_modulus == 0.0)
    bad("rock.contact_modulus", 0.0, "set (material not given)");
  validate(s.proppant);
  validate(s.rock);
  if (s.rock_model == RockModel::kHalfSpace) validate(s.half_space);
  const double phi = s.concentration / (s.proppant.density * s.pillar_height);
  if (phi < 0.05 || phi > 0.66) {
    bad("concentration / (proppant density x pillar height)", phi, "in [0.05, 0.66] (pack solid fraction)");
  }
  if (!(s.layer_areal_mass >= 0.0) || !std::isfinite(s.layer_areal_mass))
    bad("layer_areal_mass", s.layer_areal_mass, ">= 0 kg/m2 (0 = c tau/(1 + tau))");
  if (s.layout == CellLayout::kUniform && !(uniform_layer_height(s) > 2.0 * s.proppant_r_max)) {
    bad("uniform layer height m h0 / c", uniform_layer_height(s),
        "> 2 x proppant_r_max = " + std::to_string(2.0 * s.proppant_r_max) +
            " m (the layer must be thicker than its largest grain)");
  }
}

double channel_cell_fitted_rock_radius(double tau, double pillar_radius, double rock_radius) {
  return channel_cell::fitted_rock_radius(channel_cell_side_nominal(tau, pillar_radius), rock_radius);
}

}  // namespace chanfrac::dem
