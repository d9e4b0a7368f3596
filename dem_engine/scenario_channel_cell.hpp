// The channel cell of the paper (Fig. 3, §3.2, §4; DESIGN.md §5 "Channel cell" and "Measurements"):
// one proppant pillar between two bonded rock plates in a square cell that is periodic in x and y,
// closed by a servo-controlled platen through a list of closure-stress stages, measured at each stage.
//
// Geometry (SI, cell centre at x = y = 0; the pillar sits on z ∈ [0, h0] before loading):
//   - τ geometry (ChannelCellSpec::geometry): fixed-radius takes the cell side l from τ by Eq. 5
//     inverted, r/l = √(τ / (π (1 + τ))), at the given r; fixed-side takes r = l √(τ / (π (1 + τ))) at
//     the given l (channel_cell_nominal). Then l is rounded to a whole number
//     n ≥ 2 of rock lattice constants a = 4 R_rock/√3 so the periodic BCC plates tile
//     (bcc_periodic_extent); n is raised until l ≥ 2r (pillars may touch their periodic images but not
//     overlap them). The τ of the cell actually built, τ = π (r/l)² / (1 − π (r/l)²), is returned;
//     for l = 2r this is π/(4 − π) ≈ 3.66, the largest τ Eq. 5 admits.
//   - rock plates: `plate_layers` layers of a bonded BCC lattice (layers a/2 apart, corner and
//     body-centre sites alternating), thickness 2R + (L − 1) a/2; the lattice is shifted by −a/4 in x
//     and y so corner layers have rows on the channel lines x, y = ±l/2 and on the pillar's centre
//     lines. The bottom plate's upper surface (the upper extreme of its top layer) is at z = 0, the top
//     plate's lower surface at z = h0, so the initial gap everywhere is exactly h0 = w0. Bonds join the
//     touching nearest neighbours inside each plate (gap tolerance 1e-3 R_rock).
//   - platens: the outer (back) layer of each plate is glued to a rigid planar wall (kFlagDriven with
//     driver = the wall), so the platen moves the back layer rigidly and the force on that layer is the
//     platen force. The bottom platen is fixed; the top platen is servo-controlled (below). Both report
//     their stress over the cell area l² (compression positive); in equilibrium they agree.
//     With `backing = kPressure` (issue 14) the top plate has no platen: each of its n back-layer
//     particles carries the applied force σ_k l² / n towards the cell (ParticleState::ext_fz), so the
//     load is a uniform pressure on the plate's back and the plate can sag over the pillar (the paper's
//     Fig. 9). There is no servo: a stage is in equilibrium when the fixed bottom platen carries σ_k
//     within servo_tolerance and the unbalanced-force ratio is below the threshold; the top stress
//     reported is the applied one. The bottom plate stays on its fixed platen.
//   - pillar: a radius-expansion pack (pack_by_radius_expansion, cylinder mould of radius r and height
//     h0 on z ∈ [0, h0]) of radii uniform in [r_min, r_max] at the solid fraction φ0 = c / (ρ_s h0)
//     (c the areal proppant mass over the pillar footprint, DESIGN.md §5), bonded where the gap is
//     below `bond_gap_ratio` × mean radius (install_bonds, proppant–proppant only); the mould is gone
//     when the spheres enter the cell. Rock–proppant contacts are unbonded (linear unless both materials
//     are Hertz–Mindlin, pair_contact_model).
//
// Loading: for each stage target σ_k the top platen's normal velocity follows a PFC-style stress servo
// (SmoothedForceServo of servo.hpp) v = α (σ_k l² − F̄) / (Σ k_n Δt), clamped to ±platen_max_speed, where F̄ is
// the force of the proppant on the top plate (sampled every 5 steps, averaged exponentially over 20 steps)
// and Σ k_n the sum of the normal stiffnesses of those touching contacts (with none the platen closes at the
// speed limit); the velocity changes by at most max_speed/100 per step. The servo acts on the pillar's force,
// not on the platen's, and is smoothed, because the glued rock plate vibrates with a period of a few steps
// and a servo fed by the platen force excites that vibration and locks into it (observed: ±20 MPa
// limit cycles). (The World's built-in servo divides by Σ k of the platen's own contacts, i.e. the rock
// lattice, ~10⁴ × the pillar's stiffness: far too slow here.) Every `check_interval` steps the stage is
// in equilibrium when the platen itself satisfies |σ_top − σ_k| < servo_tolerance σ_k and the
// unbalanced-force ratio (World::unbalanced_force_ratio) < unbalanced_threshold; at
// max_steps_per_stage the stage is recorded with converged = false and loading continues.
//
// Time step: without density scaling Δt = timestep_safety × World::critical_timestep() (re-evaluated at
// each stage start, never increased); with density scaling (quasi-static, PFC style) Δt =
// timestep_safety × Δt_p, Δt_p the critical step of the proppant particles alone, and every particle's
// inertia is scaled so that its own critical step is at least Δt_p, i.e. it runs with the same safety
// (World::apply_density_scaling(Δt / safety), re-applied at each stage start as contacts form, never
// lowering a particle's factor: a rock grain torn out of a plate keeps the inertia it had while bonded,
// which keeps it stable when it is pinched against rock again within a stage unless it gains more
// stiffness than it had at any stage start; before 2026-12-16 the factor was recomputed from scratch
// and such a grain, scaled for its few loose contacts, blew up. campaign::point_model_revision 2); the
// largest factor is recorded.
//
// Measurements at each stage (and once before loading, `initial`):
//   - porosity: the 81 measurement spheres of pillar_measurement_spheres (centre axis, pillar radius r,
//     requested radius 7 × mean proppant radius) in the slab between the highest upper extreme of the
//     bottom surface particles and the lowest lower extreme of the top surface particles within the
//     pillar footprint (ρ ≤ r), so no sphere reaches into a plate at the current aperture; solid =
//     proppant particles only. `porosity` is the void fraction of the particle union
//     (measure_union_porosity): the share of a regular grid of 16 points per sphere diameter (≈ 2145 points
//     per sphere) that lies inside no proppant particle, mean over the spheres. The paper's proppant (E_c =
//     85 MPa) overlaps by tens of percent of a diameter at pillar stresses of 50–130 MPa, where the
//     lens-volume sum (measure_porosity, exact sphere–sphere intersections, overlaps counted twice) goes
//     negative; it is kept as `porosity_lens`. Both agree for small overlaps (to the grid's ~1 % resolution);
//   - channel aperture w_f: mean over the tracked surface particles of the top plate's lower surface
//     within 0.51 a of the cell boundary lines (distance to x = ±l/2 or y = ±l/2) of (z − R), minus the
//     same mean of (z + R) over the bottom plate's upper surface ("far ends of the plate", paper §3.2);
//   - aperture at the pillar: the same over surface particles within 0.75 a of the pillar axis;
//   - aperture profile (paper Fig. 9): surface particles within 0.51 a of the centre lines x = 0 or
//     y = 0, binned by their distance from the axis along the line in bins of width a/2;
//   - pillar height: P99(z + r) − P1(z − r) over the proppant particles (percentiles so one grain
//     lodged in a surface pocket does not set it), pillar radius √(2 ⟨ρ²⟩) over proppant centres
//     (measure_pillar_geometry; exact for a uniform disc, grows as the pillar spreads);
//   - cumulative tensile and shear bond failures (proppant and rock bonds counted apart), platen
//     stresses, unbalanced-force ratio, steps.
// Everything is seeded by `seed`; results do not depend on `threads` (World guarantee).
//
// Conventional reference (layout = kUniform; DESIGN.md §10): no pillar; a uniform proppant layer over
// the whole cell, periodic in x and y, of mass m per fracture area (uniform_layer_areal_mass) packed by
// radius expansion in the slab x, y ∈ [−l/2, l/2), z ∈ [0, h] (layer_pack_spec) at the pillar's solid
// fraction (h = uniform_layer_height), bonded as the pillar is; the faces start h apart (the top plate's
// lower surface or the top face's mean at z = h) and run the same stages. The cell side is the τ
// geometry's (τ only sets l and, by default, m). Measurements are the pillar's with the footprint the
// inscribed circle ρ ≤ l/2 (porosity spheres and slab); w_f on the cell boundary lines is the layer's
// aperture w (K_conv = k_p(φ) w, model::conventional_conductivity); `pillar_height` is the layer's
// P99 − P1 thickness; the result's tau_actual is the nominal τ and its pillar_radius 0.
//
// Rock as an elastic half-space (rock_model = kHalfSpace; DESIGN.md §10, docs/rock-face.md): no rock
// particles, no platens and no E_c calibration. The cell side is the nominal l of τ (no lattice), the
// two fracture faces are FractureFaces (dem_engine/rock_face.hpp) with E and ν of `half_space`, the
// bottom face's mean fixed at z = 0 and the top face's mean, starting at z = h0, moved by the same servo
// as the platen (on the force of the grains on the top face). Apertures are read from the face heights
// (measure_face_apertures: w_f the mean gap over the grid nodes on the channel lines, the pillar
// aperture at the axis node, the profile along the centre lines in bins of one node spacing, the
// porosity slab between the highest bottom and lowest top node over the pillar footprint); the platen
// stresses are the face forces over l². Rock bond failures do not exist (always 0).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "dem_engine/material.hpp"
#include "dem_engine/pack_tuning.hpp"
#include "dem_engine/rock_face.hpp"

namespace chanfrac::dem {

class World;

/// How τ sets the cell (DESIGN.md §10, key `cell.geometry`): at a fixed pillar radius r (the cell side
/// l from τ by Eq. 5) or at a fixed cell side l (r = l √(τ / (π (1 + τ))), pillar_radius_from_side; the
/// paper's §4.3 reading and the field's: a pulse period and pump rate fix l, τ sets r).
enum class CellGeometry { kFixedRadius, kFixedSide };

/// What the proppant forms (key `cell.layout`): the channel cell's pillar, or the conventional reference
/// of DESIGN.md §10, a uniform layer over the whole (periodic) cell with the same faces and stages.
enum class CellLayout { kPillar, kUniform };

/// How the bonded top plate is loaded (key `rock.backing`; bonded-particles rock only): its back layer
/// glued to the servo platen, or a uniform force on the back layer (a pressure, issue 14).
enum class PlateBacking { kPlaten, kPressure };

/// A channel aperture at or below this fraction of the mean grain diameter closes the fracture (DESIGN.md
/// §10; docs/formats.md "Node states"): the faces are within a tenth of a grain across the channel [-].
inline constexpr double kClosedApertureFraction = 0.1;

/// True when a channel aperture w_f [m] closes the fracture of grains of mean diameter d_ave [m]:
/// w_f ≤ kClosedApertureFraction × d_ave.
inline bool channel_closed(double channel_aperture, double d_ave) {
  return channel_aperture <= kClosedApertureFraction * d_ave;
}

/// Inputs of one channel-cell run. SI units; defaults are the paper's geometry with a coarse rock.
struct ChannelCellSpec {
  // ---- geometry --------------------------------------------------------------------------------
  double tau = 0.75;  ///< nominal τ = t_p/t_f, in (0, π/(4 − π)] [-]
  CellGeometry geometry = CellGeometry::kFixedRadius;
  double pillar_radius = 5e-3;  ///< r [m] (paper: 10 mm pillar diameter); kFixedRadius only
  double cell_side = 0.0;       ///< l [m]; kFixedSide only (r follows from τ)
  double pillar_height = 6e-3;  ///< h0 = w0 [m]
  CellLayout layout = CellLayout::kPillar;
  /// kUniform: the layer's proppant mass per fracture area [kg/m²]; 0 = the channel cell's, c τ/(1 + τ)
  /// (uniform_layer_areal_mass).
  double layer_areal_mass = 0.0;

  // ---- proppant pillar ---------------------------------------------------------------------------
  Material proppant{};              ///< paper Table 2 (data/materials/paper.mat [proppant])
  double proppant_r_min = 0.42e-3;  ///< [m] (20/40: 0.42–0.84 mm radius)
  double proppant_r_max = 0.84e-3;  ///< [m]
  double concentration = 8.0;       ///< c, areal mass over the pillar footprint [kg/m²]
  double bond_gap_ratio = 0.1;      ///< bond if gap ≤ ratio × mean proppant radius [-]
  int pack_growth_stages = PackTuning{}.growth_stages;  ///< radius expansion stages (pack_tuning.hpp)
  double pack_relax_ratio = PackTuning{}.relax_ratio;   ///< [-]
  std::size_t pack_max_steps_per_stage = PackTuning{}.max_steps_per_stage;
  std::size_t pack_max_final_steps = PackTuning{}.max_final_steps;

  // ---- rock plates --------------------------------------------------------------------------------
  Material rock{};  ///< paper Table 1 (data/materials/paper.mat [rock])
  /// E_c of the rock contacts [Pa] (the caller computes it from the target E and the calibration);
  /// the rock bond modulus Ē_c is scaled by the same factor. 0 = use rock.contact_modulus as given.
  double rock_contact_modulus = 0.0;
  double rock_radius = 1e-3;  ///< R_rock [m] (paper: 0.2 mm; coarsened, see resolution study)
  int plate_layers = 5;       ///< L ≥ 2 BCC layers per plate (odd: both faces corner layers)
  /// true: keep the nominal cell side l of τ exactly and fit the rock radius to it instead,
  /// R = l √3 / (4 n) with n = max(2, round(l / a(rock_radius))) (raised while l < 2r is impossible:
  /// l ≥ 2r always holds for τ ≤ π/(4 − π)); the actual τ then equals the nominal one. Without it the
  /// side is rounded to whole lattice constants, which at R_rock = 1 mm maps every τ in [1, 2] onto
  /// the same cell. The fitted radius differs from rock_radius by at most a/(2l) relative.
  bool fit_rock_to_cell = false;
  /// kPressure: the top plate's back layer carries σ l² / n per particle instead of a platen (file
  /// comment); bonded-particles rock only.
  PlateBacking backing = PlateBacking::kPlaten;

  // ---- rock model (the settings above are the bonded plates'; these the half-space's) -------------
  RockModel rock_model = RockModel::kBondedParticles;
  HalfSpaceRock half_space{};  ///< E, ν, face grid, update interval, relaxation (kHalfSpace only)

  // ---- loading and equilibrium ----------------------------------------------------------------------
  std::vector<double> stages;          ///< closure-stress targets [Pa], > 0, strictly increasing
  double servo_tolerance = 0.005;      ///< |σ_top − σ_k| < tol σ_k [-]
  double unbalanced_threshold = 1e-4;  ///< unbalanced-force ratio below this [-]
  std::size_t max_steps_per_stage = 200000;
  std::size_t check_interval = 100;  ///< steps between equilibrium checks
  double servo_relaxation = 0.2;     ///< α of the servo gain, (0, 1] [-]
  double platen_max_speed = 0.5;     ///< |v| limit of the servo platen [m/s]
  double damping = 0.7;              ///< local (Cundall) damping α [-]
  bool density_scaling = true;       ///< quasi-static inertia scaling (recorded)
  /// End the loading at the first stage whose channel closes (channel_closed with d_ave = r_min + r_max),
  /// as when the faces meet over a crushed pillar: that stage and the later ones are not recorded.
  bool stop_when_closed = false;
  double timestep_safety = 0.8;  ///< Δt = safety × critical step [-]

  /// > 0: the platen's |v| limit as travel per step over the mean proppant radius r̄ = (r_min + r_max)/2,
  /// v_max = platen_max_travel × r̄ / Δt, replacing platen_max_speed (stiffer grains, whose Δt is
  /// shorter, then close the same millimetres in the same steps; docs/model-identification.md §7);
  /// 0 = platen_max_speed [-]
  double platen_max_travel = 0.0;

  int threads = 1;  ///< OpenMP threads of the World (results do not depend on it)
  std::uint64_t seed = 1;
};

/// A point of the aperture profile: distance from the pillar axis along a centre line and the gap.
struct ApertureSample {
  double distance = 0.0;    ///< [m]
  double gap = 0.0;         ///< [m]
  std::size_t samples = 0;  ///< surface particles (top + bottom) in the bin
};

/// Measurements at one stress stage (or before loading). SI.
struct ChannelCellStage {
  double target_stress = 0.0;         ///< σ_k [Pa] (0 before loading)
  double platen_stress = 0.0;         ///< top platen σ over l² [Pa]
  double bottom_platen_stress = 0.0;  ///< fixed bottom platen σ over l² [Pa]
  double porosity = 0.0;              ///< pillar void fraction, mean over the measurement spheres [-]
  double porosity_stddev = 0.0;       ///< spread over the spheres [-]
  /// 1 − Σ lens volumes / sphere volume (measure_porosity): counts particle–particle overlaps twice, so
  /// it falls below `porosity` as the soft proppant overlaps and turns negative under heavy closure [-]
  double porosity_lens = 0.0;
  double measurement_radius = 0.0;        ///< radius of the measurement spheres used [m]
  double channel_aperture = 0.0;          ///< w_f at the cell boundary lines [m]
  double pillar_aperture = 0.0;           ///< gap at the pillar axis [m]
  std::vector<ApertureSample> profile;    ///< gap vs distance from the axis (Fig. 9)
  double pillar_height = 0.0;             ///< P99(z + r) − P1(z − r) of the proppant [m]
  double pillar_radius = 0.0;             ///< √(2 ⟨ρ²⟩) of the proppant centres [m]
  std::size_t tensile_failures = 0;       ///< cumulative, proppant bonds
  std::size_t shear_failures = 0;         ///< cumulative, proppant bonds
  std::size_t rock_tensile_failures = 0;  ///< cumulative, rock bonds
  std::size_t rock_shear_failures = 0;    ///< cumulative, rock bonds
  double unbalanced_ratio = 0.0;          ///< at the end of the stage [-]
  double face_residual = 0.0;             ///< half-space: max |u* − u| of the faces at the end [m]
  std::size_t steps = 0;                  ///< steps of this stage
  bool converged = false;                 ///< both equilibrium criteria met within max_steps_per_stage
  double wall_seconds = 0.0;              ///< elapsed time of the stage [s]

  /// 99th percentile over the touching proppant–proppant contacts of overlap / (R_A + R_B), the
  /// overlap over the pair's mean diameter (0 without contacts) [-]
  double overlap_p99 = 0.0;
};

/// Everything a run produces. SI.
struct ChannelCellResult {
  double cell_side = 0.0;              ///< l [m]
  double pillar_radius = 0.0;          ///< r of the mould [m] (fixed-side: from l and τ; 0 for a layer)
  double initial_gap = 0.0;            ///< faces apart before loading: h0, or the layer height [m]
  double areal_mass = 0.0;             ///< proppant mass as built over the cell area l² [kg/m²]
  double tau_actual = 0.0;             ///< τ of the built cell (Eq. 5 with the actual l) [-]
  double lattice_constant = 0.0;       ///< a = 4 R_rock/√3 [m]
  double rock_radius = 0.0;            ///< R_rock used (spec.rock_radius, or fitted to l) [m]
  double plate_thickness = 0.0;        ///< 2R + (L − 1) a/2 [m]
  double target_solid_fraction = 0.0;  ///< c / (ρ_s h0) [-]
  double pack_solid_fraction = 0.0;    ///< Σ (4/3) π r³ / (π r² h0) of the pillar as built [-]
  bool pack_converged = false;
  std::size_t pack_steps = 0;
  std::size_t rock_particles = 0;
  std::size_t proppant_particles = 0;
  std::size_t initial_bonds = 0;      ///< proppant–proppant bonds installed
  std::size_t rock_bonds = 0;         ///< bonds inside the two plates
  double bond_coordination = 0.0;     ///< mean proppant bonds per proppant particle [-]
  double rock_contact_modulus = 0.0;  ///< E_c used for the rock [Pa]
  double rock_bond_modulus = 0.0;     ///< Ē_c used for the rock bonds [Pa]
  double timestep = 0.0;              ///< Δt [s]
  double max_density_scale = 1.0;     ///< largest inertia factor (1 = no scaling) [-]
  double platen_speed_limit = 0.0;    ///< servo platen |v| limit used (platen_speed_limit()) [m/s]
  ChannelCellStage initial;           ///< before loading (stress 0, after bond installation)
  /// One per ChannelCellSpec::stages, except when the plate faces meet over the pillar (the pillar is
  /// crushed flat, e.g. τ = 0.03 carries 34 σ), or with stop_when_closed the channel closes: loading
  /// stops there and that stage and the later ones are not recorded (closed_at_stress says where).
  std::vector<ChannelCellStage> stages;
  double closed_at_stress = 0.0;  ///< target σ at which the plates met [Pa]; 0 = never
  std::size_t total_steps = 0;
  double setup_seconds = 0.0;  ///< packing and assembly [s]
  double wall_seconds = 0.0;   ///< whole run [s]
};

/// Progress of a run, reported after the setup, every `check_interval` steps and at each stage end.
struct ChannelCellProgress {
  std::size_t stage = 0;  ///< index into spec.stages of the stage running
  std::size_t stage_count = 0;
  double target_stress = 0.0;     ///< [Pa]
  double platen_stress = 0.0;     ///< [Pa]
  double unbalanced_ratio = 0.0;  ///< last check [-]
  std::size_t stage_steps = 0;
  std::size_t particles = 0;
  bool stage_done = false;  ///< this report closes the stage; `done_stage` is filled
  const ChannelCellStage* done_stage = nullptr;
  const World* world = nullptr;          ///< the simulation, for snapshots (valid during the call only)
  const FractureFaces* faces = nullptr;  ///< half-space rock: the faces (valid during the call only)
};
using ChannelCellCallback = std::function<void(const ChannelCellProgress&)>;

/// The τ geometry of a spec before any lattice rounding [m]: fixed-radius r = pillar_radius and
/// l = channel_cell_side_nominal(τ, r); fixed-side l = cell_side and r = pillar_radius_from_side(τ, l).
struct NominalCell {
  double side = 0.0;
  double pillar_radius = 0.0;
};
NominalCell channel_cell_nominal(const ChannelCellSpec& spec);

/// Uniform layout: the layer's mass per fracture area m [kg/m²], spec.layer_areal_mass or, when 0, the
/// channel cell's c τ/(1 + τ) (the pillar's areal mass c over its footprint share τ/(1 + τ) of the cell,
/// Eq. 5), so the reference holds the channel cell's proppant (DESIGN.md §10).
double uniform_layer_areal_mass(const ChannelCellSpec& spec);

/// Uniform layout: the layer's height at pack time h = m / (ρ_s φ0) = m h0 / c [m], packed at the
/// pillar's initial solid fraction φ0 = c / (ρ_s h0) (the same grains as loose as in the pillar); with
/// the default mass h = h0 τ/(1 + τ).
double uniform_layer_height(const ChannelCellSpec& spec);

/// Cell side l for a nominal τ before lattice rounding, l = r / √(τ / (π (1 + τ))) [m] (Eq. 5 inverse).
/// Throws std::invalid_argument unless 0 < τ ≤ π/(4 − π) and r > 0.
double channel_cell_side_nominal(double tau, double pillar_radius);

/// τ of a cell of side l around a pillar of radius r: π (r/l)² / (1 − π (r/l)²) (Eq. 5) [-].
/// Throws std::invalid_argument unless l ≥ 2r > 0.
double channel_cell_tau(double cell_side, double pillar_radius);

/// Cell side actually built: bcc_periodic_extent(nominal l, R_rock), raised by whole lattice
/// constants until l ≥ 2r [m].
double channel_cell_side(double tau, double pillar_radius, double rock_radius);

/// Rock radius fitted to the nominal cell side of τ (ChannelCellSpec::fit_rock_to_cell):
/// R = l √3 / (4 n), n = max(2, round(l / a(rock_radius))), l = channel_cell_side_nominal(τ, r) [m].
double channel_cell_fitted_rock_radius(double tau, double pillar_radius, double rock_radius);

/// Checks a spec; throws std::invalid_argument naming the field, its value and the allowed range.
void validate(const ChannelCellSpec& spec);

/// The servo platen's |v| limit [m/s] at time step `dt`: platen_max_travel × (r_min + r_max)/2 / dt when
/// platen_max_travel > 0, else platen_max_speed.
double platen_speed_limit(const ChannelCellSpec& spec, double dt);

/// Builds the cell, loads it through spec.stages and measures (see the file comment).
/// Throws std::invalid_argument for a bad spec.
ChannelCellResult run_channel_cell(const ChannelCellSpec& spec, const ChannelCellCallback& progress = {});

}  // namespace chanfrac::dem
