// Unconfined compression of a bonded proppant pillar between rigid platens (paper §3.1(2), Fig. 6,
// Table 2; DESIGN.md §5 "Pillar compression").
//
// Specimen: a radius-expansion pack (pack_by_radius_expansion, cylinder mould of radius r and height
// h0 on z ∈ [0, h0], radii uniform in [r_min, r_max]) at the solid fraction φ0 = c / (ρ_s h0) (c the
// areal proppant mass over the pillar footprint, DESIGN.md §5: 6, 8, 10 kg/m² ⇒ 0.377, 0.503, 0.629
// for h0 = 6 mm), bonded where the gap is below bond_gap_ratio × mean radius (install_bonds), i.e.
// the same pillar the channel cell builds. The mould is removed: the pillar stands free (no gravity,
// no lateral support) between a fixed bottom platen at z = 0 and a top platen at z = h0, both
// planar walls with friction `platen_friction` (μ of a contact = the smaller of wall and particle).
//
// Loading: the top platen moves down at ε̇ h0 (strain-controlled, ε̇ = strain_rate) until its stress
// reaches `max_stress` (default 50 MPa) or the strain reaches `max_strain`. Quasi-static: local
// damping, and density scaling (PFC style, recorded): Δt = timestep_safety × 0.3 √(m/k) of the
// largest particle (0.3: a particle with 12 contacts and bonds), and every particle's inertia scaled
// so that its own critical step (World::apply_density_scaling) is at least Δt / timestep_safety,
// re-applied every 10 curve points as contacts form.
//
// Measurements (compression positive):
//   - curve point every `sample_interval` steps: nominal stress = top-platen force / (π r²), bottom
//     platen stress alike, strain (h0 − gap)/h0, cumulative tensile and shear bond failures;
//   - at the start and whenever the top-platen stress first passes a value of `porosity_stresses`
//     (default 5, 10, …, 50 MPa; the last point is also measured at the end): porosity from the 81
//     measurement spheres of pillar_measurement_spheres (axis, initial radius r, requested sphere
//     radius 7 × mean particle radius, layers over the current platen gap), both as the union void
//     fraction (measure_union_porosity, the meaningful one under heavy overlap) and as the lens-volume
//     sum (measure_porosity, overlaps counted twice); pillar height and spreading radius
//     (measure_pillar_geometry), failures by mode, and the largest peak bond stresses σ̄ and τ̄ of the
//     intact bonds (bond_peak_stress), which show how far the bonds are from their strengths.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "dem_engine/material.hpp"
#include "dem_engine/pack_tuning.hpp"
#include "dem_engine/specimen.hpp"

namespace chanfrac::dem {

class World;

/// Inputs of one pillar compression. SI.
struct PillarSpec {
  Material proppant{};  ///< paper Table 2 (data/materials/paper.mat [proppant])
  /// The material the radius-expansion pack is built with (default: `proppant`). The pack's positions
  /// depend on the grain stiffness (the expansion is dynamic), so a calibration that varies the proppant's
  /// moduli builds every iterate's pillar on the pack of one material (dem calibrate-proppant: its start).
  std::optional<Material> pack_proppant;
  double r_min = 0.42e-3;                               ///< [m] (20/40: 0.42–0.84 mm radius)
  double r_max = 0.84e-3;                               ///< [m]
  double pillar_radius = 5e-3;                          ///< r [m] (paper: 10 mm diameter)
  double pillar_height = 6e-3;                          ///< h0 [m]
  double concentration = 8.0;                           ///< c [kg/m²]
  double bond_gap_ratio = 0.1;                          ///< bond if gap ≤ ratio × mean radius [-]
  int pack_growth_stages = PackTuning{}.growth_stages;  ///< pack_tuning.hpp
  double pack_relax_ratio = PackTuning{}.relax_ratio;
  std::size_t pack_max_steps_per_stage = PackTuning{}.max_steps_per_stage;
  std::size_t pack_max_final_steps = PackTuning{}.max_final_steps;
  double platen_friction = 0.5;  ///< [-]
  double strain_rate = 20.0;     ///< ε̇ [1/s]
  double max_stress = 50e6;      ///< stop at this top-platen stress [Pa]
  double max_strain = 0.8;       ///< or at this strain [-]
  std::vector<double> porosity_stresses{5e6, 10e6, 15e6, 20e6, 25e6, 30e6, 35e6, 40e6, 45e6, 50e6};  ///< [Pa]
  std::size_t sample_interval = 100;
  double damping = 0.7;
  double timestep_safety = 0.8;
  int threads = 1;
  std::uint64_t seed = 1;
};

/// One curve point.
struct PillarSample {
  std::uint64_t step = 0;
  double strain = 0.0;         ///< (h0 − gap)/h0 [-]
  double stress = 0.0;         ///< top platen force / (π r²) [Pa]
  double bottom_stress = 0.0;  ///< bottom platen alike [Pa]
  std::size_t tensile_failures = 0;
  std::size_t shear_failures = 0;
  double unbalanced_ratio = 0.0;
};

/// Measurements at a porosity stress (and at the start, stress 0).
struct PillarState {
  double target_stress = 0.0;  ///< the porosity_stresses value passed (0 = start; the end: max reached) [Pa]
  double stress = 0.0;         ///< top platen [Pa]
  double strain = 0.0;
  double porosity = 0.0;  ///< union void fraction, mean over the 81 spheres [-]
  double porosity_stddev = 0.0;
  double porosity_lens = 0.0;       ///< lens-volume sum (overlaps twice) [-]
  double measurement_radius = 0.0;  ///< [m]
  double height = 0.0;              ///< pillar height (particle extremes) [m]
  double mean_radius = 0.0;         ///< spreading radius √(2⟨ρ²⟩) [m]
  std::size_t tensile_failures = 0;
  std::size_t shear_failures = 0;
  double max_bond_sigma = 0.0;  ///< largest σ̄ (tension positive) over the intact bonds [Pa]
  double max_bond_tau = 0.0;    ///< largest τ̄ over the intact bonds [Pa]
};

struct PillarResult {
  double target_solid_fraction = 0.0;
  double pack_solid_fraction = 0.0;
  bool pack_converged = false;
  double pack_max_overlap = 0.0;  ///< / mean radius [-]
  std::size_t particles = 0;
  std::size_t bonds = 0;
  double bond_coordination = 0.0;
  double timestep = 0.0;
  double max_density_scale = 1.0;
  std::vector<PillarSample> curve;
  std::vector<PillarState> states;  ///< start, each porosity stress passed, and the end
  bool reached_max_stress = false;
  std::size_t first_failure_index = 0;  ///< curve index of the first bond failure (curve.size() if none)
  std::size_t steps = 0;
  double setup_seconds = 0.0;
  double wall_seconds = 0.0;
};

struct PillarProgress {
  const PillarSample* sample = nullptr;
  const PillarState* state = nullptr;  ///< set when a porosity state was just measured
  std::size_t particles = 0;
  const World* world = nullptr;  ///< the simulation, for snapshots (valid during the call only)
};
using PillarCallback = std::function<void(const PillarProgress&)>;

/// Throws std::invalid_argument naming the field, its value and the allowed range.
void validate(const PillarSpec& spec);

/// The pillar's radius-expansion pack (mould r × h0, solid fraction c/(ρ_s h0), material
/// spec.pack_proppant or spec.proppant). Validates the spec.
PackResult build_pillar_pack(const PillarSpec& spec);

/// Bonds, loads and measures the pillar on a pack from build_pillar_pack (see the file comment).
PillarResult run_pillar(const PillarSpec& spec, const PackResult& pack, const PillarCallback& progress = {});

/// Builds the pack, loads and measures the pillar: run_pillar(spec, build_pillar_pack(spec), progress).
PillarResult run_pillar(const PillarSpec& spec, const PillarCallback& progress = {});

}  // namespace chanfrac::dem
