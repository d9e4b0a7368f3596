// Numerical triaxial (and unconfined, σ3 = 0) compression test of the bonded BCC rock (paper §3.1(1),
// Fig. 4, Table 1; DESIGN.md §5 "Rock calibration"), and the calibration of E_c to a target modulus.
//
// Sample: a vertical cylinder of diameter D and height H filled with the BCC lattice of bcc_cylinder
// (monodisperse radius R, lattice axes along x, y, z: the load is along a cube axis), bonded between
// touching nearest neighbours (gap tolerance 1e-3 R; the 8 body-diagonal neighbours, coordination 8
// in the bulk). Material: the rock of the material file with E_c (and Ē_c by the same factor) set to
// `contact_modulus` when that is > 0.
//
// Boundaries: two rigid frictionless platens (z = 0 and z = H, planar walls, friction
// `platen_friction`) and, when σ3 > 0, `lateral_walls` planar walls tangent to the circle of radius
// D/2 (a regular N-gon "membrane", friction 0) each driven by the World's stress servo to σ3 over its
// own face area (2 (D/2) tan(π/N) × the current height, updated at every sample). With σ3 = 0 there is
// no lateral wall (unconfined compression: the peak is the UCS).
//
// Procedure: (1) with σ3 > 0 all walls (platens too) are servo-controlled to σ3 until every wall is
// within 1 % of σ3 and the unbalanced-force ratio is below 1e-3 (at most `max_consolidation_steps`);
// (2) the displacement reference is reset and the platens move towards each other at ±½ ε̇ H0
// (strain-controlled, ε̇ = `strain_rate`) while the lateral servos hold σ3; every `sample_interval`
// steps one curve point is recorded; (3) the run stops when the deviator has fallen below
// `stop_fraction` × its peak after the peak, or at `max_strain`.
//
// Time step Δt = timestep_safety × World::critical_timestep() (monodisperse sample: no density
// scaling), local damping `damping`.
//
// Measurements per curve point (compression positive):
//   - σ_a: mean of the two platens' normal force over the nominal area π D²/4;
//   - σ_r: mean lateral-wall stress (σ3 target when there is no lateral wall: 0);
//   - ε_a (platen): (H0 − H)/H0 from the platen separation;
//   - ε_a (gauge) and ε_r (gauge): least-squares fits of the particle displacements since the start of
//     axial loading, ε_a = −Σ(z − z̄)(u_z − ū_z)/Σ(z − z̄)², ε_r = Σ(u_x x' + u_y y')/Σ(x'² + y'²)
//     (x', y' from the axis), i.e. the homogeneous strain that best explains the particle motion (a
//     strain gauge over the whole sample, free of the platen–particle contact compliance);
//   - q = σ_a − σ3, cumulative tensile / shear bond failures, unbalanced-force ratio.
// Summary: peak q and σ_a; E = least-squares slope of q against ε_a(gauge) over the pre-peak points
// with q ∈ [e_window_lo, e_window_hi] × q_peak (default 10–50 %: the "average modulus of the linear
// part" of ISRM), ν = −slope of ε_r against ε_a over the same points; E_platen the same slope against
// ε_a(platen). Everything is deterministic (no random input unless radius_jitter > 0, seeded).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "dem_engine/material.hpp"

namespace chanfrac::dem {

/// Inputs of one triaxial test. SI.
struct TriaxialSpec {
  Material rock{};                ///< paper Table 1 (data/materials/paper.mat [rock])
  double contact_modulus = 0.0;   ///< E_c [Pa]; Ē_c scaled by the same factor; 0 = rock's own value
  double particle_radius = 1e-3;  ///< R [m]
  double radius_jitter = 0.0;     ///< BccCylinderSpec::radius_jitter [-]
  double diameter = 25e-3;        ///< D [m] (paper: 25 mm)
  double height = 50e-3;          ///< H [m] (paper: 50 mm)
  double confining_stress = 0.0;  ///< σ3 [Pa], ≥ 0 (0 = unconfined)
  int lateral_walls = 24;         ///< N of the confining polygon, ≥ 8
  double platen_friction = 0.0;   ///< μ of the platens [-]
  double strain_rate = 1.0;       ///< ε̇ [1/s] (platen-based)
  double max_strain = 0.03;       ///< stop at this axial strain [-]
  double stop_fraction = 0.8;     ///< stop once q < fraction × peak after the peak [-]
  double e_window_lo = 0.1;       ///< E fit window, fractions of the peak deviator [-]
  double e_window_hi = 0.5;
  std::size_t sample_interval = 50;  ///< steps between curve points
  std::size_t max_consolidation_steps = 50000;
  double damping = 0.7;          ///< local damping α [-]
  double timestep_safety = 0.8;  ///< Δt = safety × critical step [-]
  int threads = 1;
  std::uint64_t seed = 1;
};

/// One point of the stress–strain curve (compression positive). SI.
struct TriaxialSample {
  std::uint64_t step = 0;
  double axial_strain = 0.0;         ///< ε_a gauge (particle fit) [-]
  double axial_strain_platen = 0.0;  ///< (H0 − H)/H0 [-]
  double radial_strain = 0.0;        ///< ε_r gauge, extension positive [-]
  double axial_stress = 0.0;         ///< σ_a [Pa]
  double lateral_stress = 0.0;       ///< σ_r [Pa]
  double deviator = 0.0;             ///< q = σ_a − σ3 [Pa]
  std::size_t tensile_failures = 0;
  std::size_t shear_failures = 0;
  double unbalanced_ratio = 0.0;
};

/// Everything a run produces. SI.
struct TriaxialResult {
  std::size_t particles = 0;
  std::size_t bonds = 0;
  double coordination = 0.0;     ///< bonds per particle [-]
  double contact_modulus = 0.0;  ///< E_c used [Pa]
  double bond_modulus = 0.0;     ///< Ē_c used [Pa]
  double timestep = 0.0;         ///< Δt [s]
  double strain_per_step = 0.0;  ///< ε̇ Δt [-]
  std::size_t consolidation_steps = 0;
  bool consolidated = true;  ///< consolidation criteria met (true when σ3 = 0)
  std::vector<TriaxialSample> curve;
  double young_modulus = 0.0;         ///< E (gauge strain) [Pa]
  double young_modulus_platen = 0.0;  ///< E (platen strain) [Pa]
  double poisson_ratio = 0.0;         ///< ν [-]
  std::size_t fit_points = 0;         ///< curve points in the E window
  double peak_deviator = 0.0;         ///< q_peak [Pa]
  double peak_axial_stress = 0.0;     ///< σ_a at the peak [Pa] (= UCS when σ3 = 0)
  double peak_strain = 0.0;           ///< ε_a (gauge) at the peak [-]
  bool peak_reached = false;          ///< the deviator fell below stop_fraction × peak afterwards
  std::size_t steps = 0;              ///< all steps
  double wall_seconds = 0.0;
};

/// Progress: called at every curve point (and once after consolidation with sample == nullptr).
struct TriaxialProgress {
  const TriaxialSample* sample = nullptr;
  double peak_deviator = 0.0;
  std::size_t particles = 0;
};
using TriaxialCallback = std::function<void(const TriaxialProgress&)>;

/// Throws std::invalid_argument naming the field, its value and the allowed range.
void validate(const TriaxialSpec& spec);

/// Builds the sample, consolidates, compresses, measures (see the file comment).
TriaxialResult run_triaxial(const TriaxialSpec& spec, const TriaxialCallback& progress = {});

/// Least-squares slope of y against x (both the same length ≥ 2); NaN when x has no spread.
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

/// Calibration of E_c to a target E by the secant method on f(E_c) = E(E_c) − E_target (E is linear
/// in E_c for linear springs and stress-based bond strengths, so the first secant step from the
/// origin, E_c1 = E_c0 · E_target / E(E_c0), is already exact up to the dynamic/rate error; further
/// secant steps use the last two iterates).
struct CalibrationSpec {
  TriaxialSpec test{};           ///< the test run at every iterate (its contact_modulus = start)
  double target_modulus = 32e9;  ///< E_target [Pa]
  double tolerance = 0.02;       ///< |E − E_target| ≤ tolerance · E_target [-]
  int max_iterations = 6;
};
struct CalibrationIterate {
  double contact_modulus = 0.0;  ///< E_c [Pa]
  TriaxialResult result;
};
struct CalibrationResult {
  std::vector<CalibrationIterate> iterates;
  double contact_modulus = 0.0;  ///< E_c of the accepted iterate [Pa]
  double bond_modulus = 0.0;     ///< Ē_c of the accepted iterate [Pa]
  double young_modulus = 0.0;    ///< E it gave [Pa]
  double poisson_ratio = 0.0;
  double peak_axial_stress = 0.0;
  double modulus_per_contact_modulus = 0.0;  ///< E / E_c of the accepted iterate [-]
  bool converged = false;
};
using CalibrationCallback = std::function<void(const CalibrationIterate&)>;
CalibrationResult calibrate_rock(const CalibrationSpec& spec, const CalibrationCallback& progress = {});

}  // namespace chanfrac::dem
