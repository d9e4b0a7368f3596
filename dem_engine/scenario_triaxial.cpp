// Triaxial / unconfined compression of the bonded BCC rock, in stages: inputs → sample → walls →
// time step → consolidation (σ3 > 0) → strain-controlled axial loading with curve points → summary.
// Calibration of E_c by the secant method on top of it.
#include "dem_engine/scenario_triaxial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dem_engine/require.hpp"
#include "dem_engine/specimen.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {
namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void bad(const std::string& field, double value, const std::string& range) {
  detail::reject("triaxial", field, value, range);
}

/// Homogeneous strain that best explains the particle displacements since the reference.
struct GaugeStrain {
  double axial = 0.0;   ///< compression positive
  double radial = 0.0;  ///< extension positive
};

GaugeStrain gauge_strain(const World& w, double cx, double cy) {
  const ParticleState& p = w.particles();
  const std::size_t n = p.size();
  double zbar = 0.0, uzbar = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    zbar += p.z0[i];
    uzbar += w.displacement(i).z;
  }
  zbar /= static_cast<double>(n);
  uzbar /= static_cast<double>(n);
  double szz = 0.0, szu = 0.0, srr = 0.0, sru = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 u = w.displacement(i);
    const double dz = p.z0[i] - zbar;
    szz += dz * dz;
    szu += dz * (u.z - uzbar);
    const double xr = p.x0[i] - cx, yr = p.y0[i] - cy;
    srr += xr * xr + yr * yr;
    sru += u.x * xr + u.y * yr;
  }
  GaugeStrain g;
  g.axial = szz > 0.0 ? -szu / szz : 0.0;
  g.radial = srr > 0.0 ? sru / srr : 0.0;
  return g;
}

double wall_stress(const World& w, std::size_t k, double area) {
  return -dot(w.wall_state(k).force, w.wall(k).normal) / area;
}

}  // namespace

double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return sxy / sxx;
}

void validate(const TriaxialSpec& s) {
  validate(s.rock);
  if (!(s.contact_modulus >= 0.0) || !std::isfinite(s.contact_modulus)) {
    bad("contact_modulus", s.contact_modulus, ">= 0 Pa (0 = the material's value)");
  }
  if (!(s.particle_radius > 0.0) || !std::isfinite(s.particle_radius))
    bad("particle_radius", s.particle_radius, "> 0 m");
  if (!(s.diameter >= 8.0 * s.particle_radius)) bad("diameter", s.diameter, ">= 8 particle radii");
  if (!(s.height >= 8.0 * s.particle_radius)) bad("height", s.height, ">= 8 particle radii");
  if (!(s.radius_jitter >= 0.0 && s.radius_jitter < 0.5))
    bad("radius_jitter", s.radius_jitter, "in [0, 0.5)");
  if (!(s.confining_stress >= 0.0) || !std::isfinite(s.confining_stress)) {
    bad("confining_stress", s.confining_stress, ">= 0 Pa");
  }
  if (s.lateral_walls < 8 || s.lateral_walls > 360) bad("lateral_walls", s.lateral_walls, "in [8, 360]");
  if (!(s.platen_friction >= 0.0)) bad("platen_friction", s.platen_friction, ">= 0");
  if (!(s.strain_rate > 0.0) || !std::isfinite(s.strain_rate)) bad("strain_rate", s.strain_rate, "> 0 1/s");
  if (!(s.max_strain > 0.0 && s.max_strain < 0.5)) bad("max_strain", s.max_strain, "in (0, 0.5)");
  if (!(s.stop_fraction > 0.0 && s.stop_fraction < 1.0)) bad("stop_fraction", s.stop_fraction, "in (0, 1)");
  if (!(s.e_window_lo >= 0.0 && s.e_window_lo < s.e_window_hi && s.e_window_hi <= 1.0)) {
    bad("e_window_lo/e_window_hi", s.e_window_lo, "0 <= lo < hi <= 1");
  }
  if (s.sample_interval < 1) bad("sample_interval", 0.0, ">= 1");
  if (!(s.damping >= 0.0 && s.damping < 1.0)) bad("damping", s.damping, "in [0, 1)");
  if (!(s.timestep_safety > 0.0 && s.timestep_safety <= 1.0))
    bad("timestep_safety", s.timestep_safety, "in (0, 1]");
  if (s.threads < 0) bad("threads", s.threads, ">= 0");
}

TriaxialResult run_triaxial(const TriaxialSpec& spec, const TriaxialCallback& progress) {
  const auto t0 = Clock::now();
  validate(spec);
  TriaxialResult res;

  // ---- material --------------------------------------------------------------------------------
  const Material rock = with_contact_modulus(spec.rock, spec.contact_modulus);
  res.contact_modulus = rock.contact_modulus;
  res.bond_modulus = rock.bond_modulus;

  // ---- sample ----------------------------------------------------------------------------------
  const double rc = 0.5 * spec.diameter;
  BccCylinderSpec cs;
  cs.radius = spec.particle_radius;
  cs.cylinder = {0.0, 0.0, rc, 0.0, spec.height};
  cs.radius_jitter = spec.radius_jitter;
  cs.seed = spec.seed;
  const SphereSet set = bcc_cylinder(cs);
  WorldSettings ws;
  ws.timestep = 1e-9;  // replaced below
  ws.local_damping = spec.damping;
  ws.threads = spec.threads;
  World w(ws, {rock});
  add_spheres(w, set, 0);
  w.sort_particles_spatially();
  const BondReport br = install_bonds(w, 0, set.size(), 1e-3 * spec.particle_radius);
  res.particles = set.size();
  res.bonds = br.bonds;
  res.coordination = br.coordination;

  // ---- walls -----------------------------------------------------------------------------------
  const ParticleState& p = w.particles();
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (std::size_t i = 0; i < p.size(); ++i) {
    zmin = std::min(zmin, p.z[i] - p.radius[i]);
    zmax = std::max(zmax, p.z[i] + p.radius[i]);
  }
  const double area = std::numbers::pi * rc * rc;
  const double h0 = zmax - zmin;
  const bool confined = spec.confining_stress > 0.0;
  Wall bottom;
  bottom.point = {0.0, 0.0, zmin};
  bottom.normal = {0.0, 0.0, 1.0};
  bottom.friction = spec.platen_friction;
  Wall top = bottom;
  top.point = {0.0, 0.0, zmax};
  top.normal = {0.0, 0.0, -1.0};
  const double v_platen = 0.5 * spec.strain_rate * h0;
  for (Wall* wl : {&bottom, &top}) {
    wl->servo.enabled = confined;
    wl->servo.target_stress = spec.confining_stress;
    wl->servo.area = area;
    wl->servo.relaxation = 0.5;
    wl->servo.max_speed = 4.0 * v_platen;
  }
  const std::size_t w_bottom = w.add_wall(bottom);
  const std::size_t w_top = w.add_wall(top);
  std::vector<std::size_t> lateral;
  const double nwalls = static_cast<double>(spec.lateral_walls);
  const double face_width = 2.0 * rc * std::tan(std::numbers::pi / nwalls);
  if (confined) {
    for (int k = 0; k < spec.lateral_walls; ++k) {
      const double th = 2.0 * std::numbers::pi * static_cast<double>(k) / nwalls;
      const Vec3 u{std::cos(th), std::sin(th), 0.0};
      Wall lw;
      lw.point = Vec3{0.0, 0.0, 0.5 * (zmin + zmax)} + rc * u;
      lw.normal = -u;
      lw.friction = 0.0;
      lw.servo.enabled = true;
      lw.servo.target_stress = spec.confining_stress;
      lw.servo.area = face_width * h0;
      lw.servo.relaxation = 0.5;
      lw.servo.max_speed = 4.0 * v_platen;
      lateral.push_back(w.add_wall(lw));
    }
  }

  // ---- time step ---------------------------------------------------------------------------------
  const double dt = spec.timestep_safety * w.critical_timestep();
  if (!std::isfinite(dt)) throw std::runtime_error("triaxial: the sample has no bonded neighbours");
  w.set_timestep(dt);
  res.timestep = dt;
  res.strain_per_step = spec.strain_rate * dt;

  const auto lateral_stress = [&]() {
    if (lateral.empty()) return 0.0;
    double s = 0.0;
    for (std::size_t k : lateral) s += w.wall_state(k).stress;
    return s / static_cast<double>(lateral.size());
  };
  const auto update_lateral_area = [&]() {
    const double h = w.wall(w_top).point.z - w.wall(w_bottom).point.z;
    for (std::size_t k : lateral) w.wall(k).servo.area = face_width * h;
  };

  // ---- consolidation (σ3 > 0) --------------------------------------------------------------------
  std::size_t steps = 0;
  if (confined) {
    res.consolidated = false;
    while (res.consolidation_steps < spec.max_consolidation_steps) {
      w.step(spec.sample_interval);
      res.consolidation_steps += spec.sample_interval;
      update_lateral_area();
      bool ok = w.unbalanced_force_ratio() < 1e-3;
      for (std::size_t k = 0; k < w.wall_count(); ++k) {
        ok = ok && std::abs(w.wall_state(k).stress - spec.confining_stress) < 0.01 * spec.confining_stress;
      }
      if (ok) {
        res.consolidated = true;
        break;
      }
    }
    steps += res.consolidation_steps;
  }
  if (progress) progress({nullptr, 0.0, res.particles});

  // ---- axial loading -------------------------------------------------------------------------------
  for (std::size_t k : {w_bottom, w_top}) w.wall(k).servo.enabled = false;
  w.wall(w_bottom).velocity = {0.0, 0.0, v_platen};
  w.wall(w_top).velocity = {0.0, 0.0, -v_platen};
  w.reset_displacement_reference();
  const double gap0 = w.wall(w_top).point.z - w.wall(w_bottom).point.z;
  std::size_t peak_index = 0;
  while (true) {
    w.step(spec.sample_interval);
    steps += spec.sample_interval;
    update_lateral_area();
    TriaxialSample s;
    s.step = w.step_count();
    const double gap = w.wall(w_top).point.z - w.wall(w_bottom).point.z;
    s.axial_strain_platen = (gap0 - gap) / gap0;
    const GaugeStrain g = gauge_strain(w, 0.0, 0.0);
    s.axial_strain = g.axial;
    s.radial_strain = g.radial;
    s.axial_stress = 0.5 * (wall_stress(w, w_bottom, area) + wall_stress(w, w_top, area));
    s.lateral_stress = confined ? lateral_stress() : 0.0;
    s.deviator = s.axial_stress - spec.confining_stress;
    s.tensile_failures = w.tensile_failure_count();
    s.shear_failures = w.shear_failure_count();
    s.unbalanced_ratio = w.unbalanced_force_ratio();
    res.curve.push_back(s);
    if (s.deviator > res.peak_deviator) {
      res.peak_deviator = s.deviator;
      peak_index = res.curve.size() - 1;
    }
    if (progress) progress({&res.curve.back(), res.peak_deviator, res.particles});
    if (res.peak_deviator > 0.0 && s.deviator < spec.stop_fraction * res.peak_deviator) {
      res.peak_reached = true;
      break;
    }
    if (s.axial_strain_platen >= spec.max_strain) break;
  }
  res.steps = steps;

  // ---- summary ----------------------------------------------------------------------------------
  const TriaxialSample& pk = res.curve[peak_index];
  res.peak_axial_stress = pk.axial_stress;
  res.peak_strain = pk.axial_strain;
  std::vector<double> ea, eap, er, q;
  for (std::size_t k = 0; k <= peak_index; ++k) {
    const TriaxialSample& s = res.curve[k];
    if (s.deviator < spec.e_window_lo * res.peak_deviator ||
        s.deviator > spec.e_window_hi * res.peak_deviator)
      continue;
    ea.push_back(s.axial_strain);
    eap.push_back(s.axial_strain_platen);
    er.push_back(s.radial_strain);
    q.push_back(s.deviator);
  }
  res.fit_points = q.size();
  res.young_modulus = least_squares_slope(ea, q);
  res.young_modulus_platen = least_squares_slope(eap, q);
  // ε_r is extension positive and ε_a compression positive: ν = dε_r/dε_a.
  res.poisson_ratio = least_squares_slope(ea, er);
  res.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

CalibrationResult calibrate_rock(const CalibrationSpec& spec, const CalibrationCallback& progress) {
  if (!(spec.target_modulus > 0.0) || !std::isfinite(spec.target_modulus)) {
    bad("target_modulus", spec.target_modulus, "> 0 Pa");
  }
  if (!(spec.tolerance > 0.0 && spec.tolerance < 1.0)) bad("tolerance", spec.tolerance, "in (0, 1)");
  if (spec.max_iterations < 1) bad("max_iterations", spec.max_iterations, ">= 1");
  validate(spec.test);
  CalibrationResult out;
  double ec = spec.test.contact_modulus > 0.0 ? spec.test.contact_modulus : spec.test.rock.contact_modulus;
  double prev_ec = 0.0, prev_f = -spec.target_modulus;  // the origin: E(0) = 0
  for (int it = 0; it < spec.max_iterations; ++it) {
    TriaxialSpec t = spec.test;
    t.contact_modulus = ec;
    CalibrationIterate iter{ec, run_triaxial(t)};
    const double e = iter.result.young_modulus;
    if (!std::isfinite(e) || !(e > 0.0)) {
      throw std::runtime_error(
          "calibrate_rock: the triaxial test at E_c = " + std::to_string(ec) +
          " Pa gave no modulus (too few curve points in the E window; lower the strain rate "
          "or the sample interval)");
    }
    out.iterates.push_back(iter);
    if (progress) progress(out.iterates.back());
    const double f = e - spec.target_modulus;
    if (std::abs(f) <= spec.tolerance * spec.target_modulus) {
      out.converged = true;
      break;
    }
    const double next = ec - f * (ec - prev_ec) / (f - prev_f);
    prev_ec = ec;
    prev_f = f;
    ec = next > 0.0 ? next : 0.5 * ec;
  }
  // The accepted iterate: the converged one, else the closest.
  std::size_t best = out.iterates.size() - 1;
  if (!out.converged) {
    for (std::size_t k = 0; k < out.iterates.size(); ++k) {
      if (std::abs(out.iterates[k].result.young_modulus - spec.target_modulus) <
          std::abs(out.iterates[best].result.young_modulus - spec.target_modulus)) {
        best = k;
      }
    }
  }
  const TriaxialResult& r = out.iterates[best].result;
  out.contact_modulus = r.contact_modulus;
  out.bond_modulus = r.bond_modulus;
  out.young_modulus = r.young_modulus;
  out.poisson_ratio = r.poisson_ratio;
  out.peak_axial_stress = r.peak_axial_stress;
  out.modulus_per_contact_modulus = r.young_modulus / r.contact_modulus;
  return out;
}

}  // namespace chanfrac::dem
