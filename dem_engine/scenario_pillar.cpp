// Pillar compression, in stages: inputs → pack and bonds → platens → time step and density scaling →
// strain-controlled loading with curve points and porosity states → summary.
#include "dem_engine/scenario_pillar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dem_engine/measure.hpp"
#include "dem_engine/require.hpp"
#include "dem_engine/specimen.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {
namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("pillar", field, value, range);
}

}  // namespace

void validate(const PillarSpec& s) {
  validate(s.proppant);
  if (!(s.r_min > 0.0)) bad("r_min", s.r_min, "> 0 m");
  if (!(s.r_max >= s.r_min)) bad("r_max", s.r_max, ">= r_min");
  if (!(s.pillar_radius > 2.0 * s.r_max)) bad("pillar_radius", s.pillar_radius, "> 2 r_max");
  if (!(s.pillar_height > 2.0 * s.r_max)) bad("pillar_height", s.pillar_height, "> 2 r_max");
  if (!(s.concentration > 0.0)) bad("concentration", s.concentration, "> 0 kg/m2");
  const double phi = s.concentration / (s.proppant.density * s.pillar_height);
  if (phi < 0.05 || phi > 0.66) {
    bad("concentration / (proppant density x pillar height)", phi, "in [0.05, 0.66] (pack solid fraction)");
  }
  if (!(s.bond_gap_ratio >= 0.0 && s.bond_gap_ratio <= 1.0))
    bad("bond_gap_ratio", s.bond_gap_ratio, "in [0, 1]");
  if (!(s.platen_friction >= 0.0)) bad("platen_friction", s.platen_friction, ">= 0");
  if (!(s.strain_rate > 0.0) || !std::isfinite(s.strain_rate)) bad("strain_rate", s.strain_rate, "> 0 1/s");
  if (!(s.max_stress > 0.0)) bad("max_stress", s.max_stress, "> 0 Pa");
  if (!(s.max_strain > 0.0 && s.max_strain < 0.95)) bad("max_strain", s.max_strain, "in (0, 0.95)");
  for (std::size_t k = 0; k < s.porosity_stresses.size(); ++k) {
    if (!(s.porosity_stresses[k] > 0.0) ||
        (k > 0 && !(s.porosity_stresses[k] > s.porosity_stresses[k - 1]))) {
      bad("porosity_stresses[" + std::to_string(k) + "]", s.porosity_stresses[k],
          "> 0 and strictly increasing");
    }
  }
  if (s.sample_interval < 1) bad("sample_interval", 0.0, ">= 1");
  if (!(s.damping >= 0.0 && s.damping < 1.0)) bad("damping", s.damping, "in [0, 1)");
  if (!(s.timestep_safety > 0.0 && s.timestep_safety <= 1.0))
    bad("timestep_safety", s.timestep_safety, "in (0, 1]");
  if (s.threads < 0) bad("threads", s.threads, ">= 0");
}

PackResult build_pillar_pack(const PillarSpec& spec) {
  validate(spec);
  const Material& m = spec.pack_proppant ? *spec.pack_proppant : spec.proppant;
  if (spec.pack_proppant) validate(m);
  return pack_by_radius_expansion(
      pillar_pack_spec(spec.pillar_radius, spec.pillar_height, spec.r_min, spec.r_max,
                       spec.concentration / (spec.proppant.density * spec.pillar_height), m,
                       {spec.pack_growth_stages, spec.pack_relax_ratio, spec.pack_max_steps_per_stage,
                        spec.pack_max_final_steps, spec.threads, spec.seed}));
}

PillarResult run_pillar(const PillarSpec& spec, const PillarCallback& progress) {
  const auto t0 = Clock::now();
  const PackResult pack = build_pillar_pack(spec);
  PillarResult res = run_pillar(spec, pack, progress);
  const double pack_seconds = std::chrono::duration<double>(Clock::now() - t0).count() - res.wall_seconds;
  res.setup_seconds += pack_seconds;
  res.wall_seconds += pack_seconds;
  return res;
}

PillarResult run_pillar(const PillarSpec& spec, const PackResult& pack, const PillarCallback& progress) {
  const auto t0 = Clock::now();
  validate(spec);
  PillarResult res;
  const double h0 = spec.pillar_height;
  const double r = spec.pillar_radius;
  res.target_solid_fraction = spec.concentration / (spec.proppant.density * h0);

  // ---- bonds on the pack ----------------------------------------------------------------------------
  res.pack_solid_fraction = pack.solid_fraction;
  res.pack_converged = pack.converged;
  res.pack_max_overlap = pack.max_overlap / pack.mean_radius;

  WorldSettings ws;
  ws.timestep = 1e-9;  // replaced below
  ws.local_damping = spec.damping;
  ws.threads = spec.threads;
  World w(ws, {spec.proppant});
  add_spheres(w, pack.spheres, 0);
  w.sort_particles_spatially();
  const std::size_t n = pack.spheres.size();
  const BondReport br = install_bonds(w, 0, n, spec.bond_gap_ratio * pack.mean_radius);
  res.particles = n;
  res.bonds = br.bonds;
  res.bond_coordination = br.coordination;

  // ---- platens ----------------------------------------------------------------------------------
  Wall bottom;
  bottom.point = {0.0, 0.0, 0.0};
  bottom.normal = {0.0, 0.0, 1.0};
  bottom.friction = spec.platen_friction;
  Wall top = bottom;
  top.point = {0.0, 0.0, h0};
  top.normal = {0.0, 0.0, -1.0};
  const std::size_t w_bottom = w.add_wall(bottom);
  const std::size_t w_top = w.add_wall(top);

  // ---- time step and density scaling ---------------------------------------------------------------
  double rmax = 0.0;
  for (double ri : pack.spheres.radii) rmax = std::max(rmax, ri);
  const double m_big = sphere_mass(spec.proppant.density, rmax);
  const double k_big = particle_normal_stiffness(spec.proppant, rmax);
  const double dt_p = 0.3 * std::sqrt(m_big / k_big);
  const double dt = spec.timestep_safety * dt_p;
  w.set_timestep(dt);
  res.timestep = dt;
  res.max_density_scale = w.apply_density_scaling(dt_p);
  res.setup_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  const double area = std::numbers::pi * r * r;
  const auto measure_state = [&](double target) {
    PillarState st;
    st.target_stress = target;
    st.stress = -dot(w.wall_state(w_top).force, w.wall(w_top).normal) / area;
    const double gap = w.wall(w_top).point.z - w.wall(w_bottom).point.z;
    st.strain = (h0 - gap) / h0;
    const PillarGeometry g = measure_pillar_geometry(w.particles(), 0.0, 0.0);
    st.height = g.height;
    st.mean_radius = g.mean_radius;
    PillarSphereLayout layout;
    layout.pillar_radius = r;
    layout.z_bottom = w.wall(w_bottom).point.z;
    layout.height = gap;
    layout.requested_radius = 7.0 * pack.mean_radius;
    const auto spheres = pillar_measurement_spheres(layout);
    st.measurement_radius = pillar_measurement_radius(layout);
    const PorosityMeasurement uni = measure_union_porosity(w, spheres);
    st.porosity = uni.mean;
    st.porosity_stddev = uni.stddev;
    st.porosity_lens = measure_porosity(w, spheres).mean;
    st.tensile_failures = w.tensile_failure_count();
    st.shear_failures = w.shear_failure_count();
    const BondArrays& b = w.bonds();
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (b.state[k] != BondFailureMode::kIntact) continue;
      const BondStress bs = bond_peak_stress(b.params[k], b.load(k));
      st.max_bond_sigma = std::max(st.max_bond_sigma, bs.sigma);
      st.max_bond_tau = std::max(st.max_bond_tau, bs.tau);
    }
    res.states.push_back(st);
    if (progress) progress({nullptr, &res.states.back(), n, &w});
  };
  measure_state(0.0);

  // ---- loading --------------------------------------------------------------------------------------
  w.wall(w_top).velocity = {0.0, 0.0, -spec.strain_rate * h0};
  std::size_t next_porosity = 0;
  std::size_t samples = 0;
  res.first_failure_index = std::numeric_limits<std::size_t>::max();
  while (true) {
    w.step(spec.sample_interval);
    res.steps += spec.sample_interval;
    if (++samples % 10 == 0)
      res.max_density_scale = std::max(res.max_density_scale, w.apply_density_scaling(dt_p));
    PillarSample s;
    s.step = w.step_count();
    const double gap = w.wall(w_top).point.z - w.wall(w_bottom).point.z;
    s.strain = (h0 - gap) / h0;
    s.stress = -dot(w.wall_state(w_top).force, w.wall(w_top).normal) / area;
    s.bottom_stress = -dot(w.wall_state(w_bottom).force, w.wall(w_bottom).normal) / area;
    s.tensile_failures = w.tensile_failure_count();
    s.shear_failures = w.shear_failure_count();
    s.unbalanced_ratio = w.unbalanced_force_ratio();
    res.curve.push_back(s);
    if (s.tensile_failures + s.shear_failures > 0 &&
        res.first_failure_index == std::numeric_limits<std::size_t>::max()) {
      res.first_failure_index = res.curve.size() - 1;
    }
    if (progress) progress({&res.curve.back(), nullptr, n, &w});
    const bool done_stress = s.stress >= spec.max_stress;
    const bool done_strain = s.strain >= spec.max_strain;
    while (next_porosity < spec.porosity_stresses.size() &&
           s.stress >= spec.porosity_stresses[next_porosity]) {
      // One measurement per crossing; several thresholds passed in one interval share it.
      std::size_t last = next_porosity;
      while (last + 1 < spec.porosity_stresses.size() && s.stress >= spec.porosity_stresses[last + 1]) ++last;
      measure_state(spec.porosity_stresses[last]);
      next_porosity = last + 1;
    }
    if (done_stress || done_strain) {
      res.reached_max_stress = done_stress;
      if (res.states.back().stress != s.stress) measure_state(s.stress);
      break;
    }
  }
  if (res.first_failure_index == std::numeric_limits<std::size_t>::max())
    res.first_failure_index = res.curve.size();
  res.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

}  // namespace chanfrac::dem
