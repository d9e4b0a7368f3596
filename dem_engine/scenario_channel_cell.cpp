// Channel cell scenario, in stages: inputs → geometry → materials → rock plates and platens → pillar
// pack and bonds → time step → measure before loading → stress stages (servo, equilibrium, measure).
#include "dem_engine/scenario_channel_cell.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "dem_engine/cell_geometry.hpp"
#include "dem_engine/channel_cell_internal.hpp"
#include "dem_engine/servo.hpp"
#include "dem_engine/specimen.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {
namespace {

using namespace channel_cell;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Servo signal conditioning (servo.hpp, SmoothedForceServo): the face force is sampled every 5 steps
/// (a sample costs about a quarter of a step) and averaged exponentially over 20 steps, and the platen
/// velocity changes by at most max_speed / 100 per step, so the servo does not excite (and then feed on)
/// the rock plate's own vibration, whose period is a few steps.
SmoothedServoSettings platen_servo(const ChannelCellSpec& spec, double dt) {
  return {spec.servo_relaxation, platen_speed_limit(spec, dt), 5, 20.0, 100.0};
}

/// What the pillar does to the top plate: the upward force of the proppant contacts on the top plate
/// and the Σ k_n of those touching contacts (their tangent stiffness, ContactInfo::normal_stiffness).
struct FaceLoad {
  double force = 0.0;      ///< [N], compression positive
  double stiffness = 0.0;  ///< [N/m]
};

FaceLoad face_load(const World& world, const Cell& c, const std::vector<char>& top_plate) {
  if (c.faces != nullptr) return {c.faces->top().totals().force, c.faces->top().totals().stiffness};
  const ParticleState& p = world.particles();
  FaceLoad f;
  world.for_each_contact([&](const ContactInfo& ci) {
    if (!ci.touching) return;
    const bool at = top_plate[ci.a] != 0, bt = top_plate[ci.b] != 0;
    if (at == bt) return;
    if (p.material[at ? ci.b : ci.a] != kProppant) return;
    f.force += at ? -ci.force.z : ci.force.z;  // ci.force acts on b
    f.stiffness += ci.normal_stiffness;
  });
  return f;
}

/// Progress reports of a run (a no-op without a callback).
struct Reporter {
  const ChannelCellCallback& progress;
  const ChannelCellSpec& spec;
  const World& world;
  const Cell& c;
  void operator()(std::size_t k, double target, double ratio, std::size_t steps,
                  const ChannelCellStage* done) const {
    if (!progress) return;
    ChannelCellProgress pr;
    pr.stage = k;
    pr.stage_count = spec.stages.size();
    pr.target_stress = target;
    pr.platen_stress = c.top_stress(world);
    pr.unbalanced_ratio = ratio;
    pr.stage_steps = steps;
    pr.particles = world.particles().size();
    pr.stage_done = done != nullptr;
    pr.done_stage = done;
    pr.world = &world;
    pr.faces = c.faces;
    progress(pr);
  }
};

/// Loads stage k under PlateBacking::kPressure: each back-layer particle of the top plate carries
/// σ_k l² / n towards the cell; no servo. Converged when the bottom platen carries σ_k within
/// servo_tolerance and the unbalanced ratio is below the threshold at a check.
void load_stage_pressure(World& world, const Cell& c, const ChannelCellSpec& spec, std::size_t k,
                         const Reporter& report, ChannelCellStage& st) {
  const double target = spec.stages[k];
  const double f = target * c.l * c.l / static_cast<double>(c.top_back.size());
  ParticleState& p = world.particles();
  for (std::size_t i : c.top_back) p.set_applied_force(i, {0.0, 0.0, -f});
  std::size_t steps = 0;
  while (steps < spec.max_steps_per_stage) {
    world.step();
    ++steps;
    if (steps % spec.check_interval != 0) continue;
    const double ratio = world.unbalanced_force_ratio();
    report(k, target, ratio, steps, nullptr);
    if (std::abs(c.bottom_stress(world) - target) < spec.servo_tolerance * target &&
        ratio < spec.unbalanced_threshold) {
      st.converged = true;
      break;
    }
  }
  st.steps = steps;
  st.unbalanced_ratio = world.unbalanced_force_ratio();
}

/// Loads stage k: the servo drives the top platen towards σ_k l² until both equilibrium criteria hold
/// at a check or max_steps_per_stage is reached. Fills st.converged, st.steps, st.unbalanced_ratio.
void load_stage(World& world, const Cell& c, FractureFaces* faces, const ChannelCellSpec& spec,
                const std::vector<char>& top_plate, std::size_t k, const Reporter& report,
                ChannelCellStage& st) {
  const double target = spec.stages[k];
  const double area = c.l * c.l;
  double ratio = std::numeric_limits<double>::infinity();
  std::size_t steps = 0;
  SmoothedForceServo servo(platen_servo(spec, world.settings().timestep));
  {
    const FaceLoad fl = face_load(world, c, top_plate);
    servo.start(fl.force, fl.stiffness);  // the platen is at rest between stages
  }
  while (steps < spec.max_steps_per_stage) {
    if (servo.wants_sample(steps)) {
      const FaceLoad fl = face_load(world, c, top_plate);
      servo.sample(fl.force, fl.stiffness);
    }
    const double vn = servo.velocity(target * area, world.settings().timestep);
    if (faces != nullptr) {
      faces->top().set_velocity(-vn);  // positive vn closes
      faces->apply(world);
      world.step();
      faces->advance(world.settings().timestep);
    } else {
      world.wall(c.top_wall).velocity = {0.0, 0.0, -vn};  // normal is −z: positive vn closes
      world.step();
    }
    ++steps;
    if (steps % spec.check_interval != 0) continue;
    const double sigma = c.top_stress(world);
    ratio = world.unbalanced_force_ratio();
    const bool stress_ok = std::abs(sigma - target) < spec.servo_tolerance * target;
    report(k, target, ratio, steps, nullptr);
    if (stress_ok && ratio < spec.unbalanced_threshold) {
      st.converged = true;
      break;
    }
  }
  if (faces != nullptr) {
    faces->top().set_velocity(0.0);
  } else {
    world.wall(c.top_wall).velocity = {};
  }
  st.steps = steps;
  st.unbalanced_ratio = world.unbalanced_force_ratio();
}

/// The cell side, lattice constant and plate thickness of the spec (spec.pillar_radius already the τ
/// geometry's, spec.rock_radius already fitted) around the nominal side l of the τ geometry.
Cell cell_geometry(const ChannelCellSpec& spec, double nominal_side, ChannelCellResult& res) {
  Cell c;
  c.r = spec.pillar_radius;
  const bool half_space = spec.rock_model == RockModel::kHalfSpace;
  if (!half_space) c.a = bcc_lattice_constant(spec.rock_radius);
  if (half_space) {  // no lattice: the nominal side, the face grid spacing in place of a
    c.l = nominal_side;
    c.a = c.l / static_cast<double>(spec.half_space.grid);
  } else if (spec.fit_rock_to_cell) {
    c.l = nominal_side;
    c.a = c.l / std::round(c.l / c.a);  // the same number, free of round-off in l / a
  } else {
    c.l = lattice_cell_side(nominal_side, spec.pillar_radius, spec.rock_radius);
  }
  res.rock_radius = spec.rock_radius;
  res.cell_side = c.l;
  res.pillar_radius = c.r;
  res.tau_actual = channel_cell_tau(c.l, c.r);
  c.uniform = spec.layout == CellLayout::kUniform;
  c.h0 = c.uniform ? uniform_layer_height(spec) : spec.pillar_height;
  res.initial_gap = c.h0;
  if (c.uniform) {  // no pillar: the footprint of the measurements is the inscribed circle
    c.r = 0.5 * c.l;
    res.pillar_radius = 0.0;
    res.tau_actual = spec.tau;
  }
  res.lattice_constant = half_space ? 0.0 : c.a;
  res.plate_thickness =
      half_space ? 0.0 : 2.0 * spec.rock_radius + 0.5 * c.a * static_cast<double>(spec.plate_layers - 1);
  res.target_solid_fraction = spec.concentration / (spec.proppant.density * spec.pillar_height);
  return c;
}

/// The periodic box (x, y) around the plates, the materials rock (0) and proppant (1).
World make_world(const ChannelCellSpec& spec, const Cell& c, const Material& rock,
                 const ChannelCellResult& res) {
  const double T = res.plate_thickness, h0 = c.h0;
  WorldSettings ws;
  ws.timestep = 1e-9;  // replaced once the critical step is known
  ws.local_damping = spec.damping;
  ws.box.lo = {-0.5 * c.l, -0.5 * c.l, -T - c.l};
  ws.box.hi = {0.5 * c.l, 0.5 * c.l, h0 + T + c.l};
  ws.box.periodic = {true, true, false};
  ws.threads = spec.threads;
  return World(ws, {rock, spec.proppant});
}

/// Rock plates glued to their platens (bottom fixed, top driven by load_stage), bonded.
void add_plates(World& world, const ChannelCellSpec& spec, Cell& c, ChannelCellResult& res) {
  const double T = res.plate_thickness, h0 = c.h0;
  Wall bottom;
  bottom.point = {0.0, 0.0, -T};
  bottom.normal = {0.0, 0.0, 1.0};
  bottom.servo.area = c.l * c.l;
  Wall top = bottom;
  top.point = {0.0, 0.0, h0 + T};
  top.normal = {0.0, 0.0, -1.0};
  if (spec.backing == PlateBacking::kPressure) top.point.z += 0.5 * c.l;  // no platen: out of reach
  c.bottom_wall = world.add_wall(bottom);
  c.top_wall = world.add_wall(top);
  const double eps = 1e-6 * c.a;  // keeps the last layer inside the box against round-off
  add_plate(world, spec, c, -T, eps, true, c.bottom_wall);
  c.top_plate_first = world.particles().size();
  add_plate(world, spec, c, h0, h0 + T + eps, false, c.top_wall);
  c.top_plate_count = world.particles().size() - c.top_plate_first;
  res.rock_particles = world.particles().size();
  res.rock_bonds = install_bonds(world, 0, res.rock_particles, 1e-3 * spec.rock_radius).bonds;
}

/// The proppant: radius expansion in the pillar mould (or the periodic slab of a uniform layer), then
/// proppant–proppant bonds.
void add_proppant(World& world, const ChannelCellSpec& spec, Cell& c, ChannelCellResult& res) {
  const PackTuning tuning{spec.pack_growth_stages,   spec.pack_relax_ratio, spec.pack_max_steps_per_stage,
                          spec.pack_max_final_steps, spec.threads,          spec.seed};
  const double phi = res.target_solid_fraction;
  const PackResult pack =
      pack_by_radius_expansion(c.uniform ? layer_pack_spec(c.l, c.h0, spec.proppant_r_min,
                                                           spec.proppant_r_max, phi, spec.proppant, tuning)
                                         : pillar_pack_spec(c.r, c.h0, spec.proppant_r_min,
                                                            spec.proppant_r_max, phi, spec.proppant, tuning));
  res.pack_converged = pack.converged;
  res.pack_steps = pack.steps;
  double solid = 0.0, rsum = 0.0;
  for (double ri : pack.spheres.radii) {
    solid += 4.0 / 3.0 * std::numbers::pi * ri * ri * ri;
    rsum += ri;
  }
  res.pack_solid_fraction = solid / pack.container_volume;
  res.areal_mass = spec.proppant.density * solid / (c.l * c.l);
  const double r_mean = rsum / static_cast<double>(pack.spheres.size());
  c.requested_sphere_radius = 7.0 * r_mean;
  c.proppant_first = add_spheres(world, pack.spheres, kProppant, kFlagNone);
  c.proppant_count = pack.spheres.size();
  res.proppant_particles = c.proppant_count;
  const BondReport br =
      install_bonds(world, c.proppant_first, c.proppant_count, spec.bond_gap_ratio * r_mean);
  res.initial_bonds = br.bonds;
  res.bond_coordination = br.coordination;
}

/// Critical time step and density scaling of the grains, with the faces' stiffness when the rock is the
/// half-space (FractureFaces), else the World's own.
double critical_step(World& world, const FractureFaces* faces) {
  return faces != nullptr ? faces->critical_timestep(world) : world.critical_timestep();
}
double scale_inertia(World& world, FractureFaces* faces, double target_dt, bool keep_larger) {
  return faces != nullptr ? faces->apply_density_scaling(world, target_dt, keep_larger)
                          : world.apply_density_scaling(target_dt, keep_larger);
}

/// Time step and density scaling (file comment of scenario_channel_cell.hpp).
void set_timestep(World& world, const ChannelCellSpec& spec, const Cell& c, FractureFaces* faces,
                  ChannelCellResult& res) {
  ParticleState& p = world.particles();
  if (spec.density_scaling) {
    for (std::size_t i = 0; i < c.proppant_first; ++i) p.density_scale[i] = 1e12;  // rock out of the min
    const double dt_p = world.critical_timestep();
    for (std::size_t i = 0; i < c.proppant_first; ++i) p.density_scale[i] = 1.0;
    res.timestep = spec.timestep_safety * dt_p;
    world.set_timestep(res.timestep);
    res.max_density_scale = scale_inertia(world, faces, dt_p, false);
  } else {
    res.timestep = spec.timestep_safety * critical_step(world, faces);
    world.set_timestep(res.timestep);
  }
  if (!(res.timestep > 0.0) || !std::isfinite(res.timestep)) {
    throw std::runtime_error("channel cell: no finite critical time step (no particle has a neighbour)");
  }
}

/// At a stage start after the first: density scaling re-applied (never lowering a factor), or without it
/// the time step re-evaluated (never increased).
void restep(World& world, const ChannelCellSpec& spec, FractureFaces* faces, ChannelCellResult& res) {
  if (spec.density_scaling) {
    res.max_density_scale = std::max(res.max_density_scale,
                                     scale_inertia(world, faces, res.timestep / spec.timestep_safety, true));
  } else {
    const double dt = std::min(res.timestep, spec.timestep_safety * critical_step(world, faces));
    res.timestep = dt;
    world.set_timestep(dt);
  }
}

/// Half-space rock: the two faces (bottom mean at 0, top mean at h0), coupled to the proppant.
std::optional<FractureFaces> make_faces(const ChannelCellSpec& spec, const Cell& c) {
  if (spec.rock_model != RockModel::kHalfSpace) return std::nullopt;
  const RockFaceSpec fs{.side = c.l,
                        .origin_x = -0.5 * c.l,
                        .origin_y = -0.5 * c.l,
                        .mean_height = 0.0,
                        .facing_up = true,
                        .rock = spec.half_space,
                        .material = spec.rock};
  RockFaceSpec ts = fs;
  ts.mean_height = c.h0;
  ts.facing_up = false;
  std::vector<std::size_t> grains(c.proppant_count);
  for (std::size_t k = 0; k < c.proppant_count; ++k) grains[k] = c.proppant_first + k;
  return std::optional<FractureFaces>(std::in_place, fs, ts, std::move(grains));
}

}  // namespace

double platen_speed_limit(const ChannelCellSpec& spec, double dt) {
  if (!(spec.platen_max_travel > 0.0)) return spec.platen_max_speed;
  return spec.platen_max_travel * 0.5 * (spec.proppant_r_min + spec.proppant_r_max) / dt;
}

ChannelCellResult run_channel_cell(const ChannelCellSpec& spec_in, const ChannelCellCallback& progress) {
  const auto t_start = Clock::now();
  // ---- inputs --------------------------------------------------------------------------------------
  validate(spec_in);
  ChannelCellSpec spec = spec_in;
  const NominalCell nominal = channel_cell_nominal(spec);
  spec.pillar_radius = nominal.pillar_radius;  // fixed-side: r from l and τ
  const bool half_space = spec.rock_model == RockModel::kHalfSpace;
  if (half_space) {  // no rock particles: no lattice, one nominal "layer"
    spec.rock_radius = 0.0;
    spec.plate_layers = 1;
  } else if (spec.fit_rock_to_cell) {
    spec.rock_radius = fitted_rock_radius(nominal.side, spec.rock_radius);
  }
  ChannelCellResult res;
  // ---- geometry and materials ------------------------------------------------------------------------
  Cell c = cell_geometry(spec, nominal.side, res);
  const Material rock = with_contact_modulus(spec.rock, spec.rock_contact_modulus);
  res.rock_contact_modulus = rock.contact_modulus;
  res.rock_bond_modulus = rock.bond_modulus;
  World world = make_world(spec, c, rock, res);
  // ---- particles: rock plates and platens, then the pillar --------------------------------------------
  if (!half_space) add_plates(world, spec, c, res);
  add_proppant(world, spec, c, res);
  std::optional<FractureFaces> faces = make_faces(spec, c);
  if (faces) c.faces = &*faces;
  FractureFaces* const fp = faces ? &*faces : nullptr;
  // ---- time step ----------------------------------------------------------------------------------------
  set_timestep(world, spec, c, fp, res);
  // ---- before loading -----------------------------------------------------------------------------------
  res.platen_speed_limit = platen_speed_limit(spec, res.timestep);
  measure(world, c, res.initial);
  res.setup_seconds = seconds_since(t_start);
  const Reporter report{progress, spec, world, c};
  report(0, 0.0, 0.0, 0, &res.initial);
  // ---- stress stages ------------------------------------------------------------------------------------
  std::vector<char> top_plate(world.particles().size(), 0);
  for (std::size_t i = c.top_plate_first; i < c.top_plate_first + c.top_plate_count; ++i) top_plate[i] = 1;
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    const auto t_stage = Clock::now();
    if (k > 0) restep(world, spec, fp, res);
    ChannelCellStage st;
    st.target_stress = spec.stages[k];
    if (c.top_back.empty()) {
      load_stage(world, c, fp, spec, top_plate, k, report, st);
    } else {
      load_stage_pressure(world, c, spec, k, report, st);
    }
    try {
      measure(world, c, st);
    } catch (const PlatesTouch&) {
      // The pillar is crushed flat (very small τ carries σ (1 + τ)/τ): no porosity can be measured at
      // this or any higher stage. The stages so far are the result; the rest are not recorded.
      res.closed_at_stress = st.target_stress;
      res.total_steps += st.steps;
      break;
    }
    if (spec.stop_when_closed &&
        channel_closed(st.channel_aperture, spec.proppant_r_min + spec.proppant_r_max)) {
      res.closed_at_stress = st.target_stress;  // the channel closed: K = 0 here and above
      res.total_steps += st.steps;
      break;
    }
    st.wall_seconds = seconds_since(t_stage);
    res.total_steps += st.steps;
    res.stages.push_back(st);
    report(k, st.target_stress, st.unbalanced_ratio, st.steps, &res.stages.back());
  }
  res.wall_seconds = seconds_since(t_start);
  return res;
}

}  // namespace chanfrac::dem
