// Specimen builders of the bonded-particle model (DESIGN.md §5): rock as a body-centred cubic lattice
// of bonded spheres, proppant packs by radius expansion, and bond installation with a gap tolerance.
//
// The builders are split in two layers: pure generators that return sphere sets (positions + radii,
// seeded, no World needed) and small helpers that add a set to a World with a material. Everything
// is deterministic for a given spec (the spec carries its seed); no global RNG.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "dem_engine/material.hpp"
#include "dem_engine/pack_tuning.hpp"
#include "dem_engine/vec3.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {

/// A set of spheres (centres and radii, SI) not yet in a World.
struct SphereSet {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  [[nodiscard]] std::size_t size() const { return centres.size(); }
};

/// Axis-aligned box [lo, hi] [m].
struct BoxRegion {
  Vec3 lo{};
  Vec3 hi{};
};

/// Vertical cylinder: axis parallel to z through (centre_x, centre_y), z ∈ [z_lo, z_hi] [m].
struct CylinderRegion {
  double centre_x = 0.0;
  double centre_y = 0.0;
  double radius = 0.0;
  double z_lo = 0.0;
  double z_hi = 0.0;
};

// ---- rock: body-centred cubic lattice ----------------------------------------------------------

/// BCC lattice constant for spheres of radius R whose nearest neighbours (the body diagonal
/// neighbours at distance a√3/2) touch: a = 4R/√3 [m].
double bcc_lattice_constant(double radius);

/// The periodic extent closest to `length` that is a whole number n ≥ 2 of lattice constants:
/// n = max(2, round(length / a)), returns n·a [m]. Use it to size a periodic Box before building
/// the World; build_bcc_box then checks the box.
double bcc_periodic_extent(double length, double radius);

/// Rock lattice filling a box. Lattice sites are the cube corners (i, j, k)·a and the body centres
/// (i + ½, j + ½, k + ½)·a of a lattice anchored at lo + (¼a or R, ...):
/// - a periodic axis must have hi − lo = n·a (n ≥ 2, relative tolerance 1e-9; see
///   bcc_periodic_extent) and gets 2n sites per lattice row, offsets ¼a and ¾a, so the lattice is
///   continuous across the periodic boundary;
/// - a non-periodic axis places its first site at lo + R and keeps every site whose sphere lies
///   inside [lo, hi] (centre within [lo + R, hi − R]).
/// `radius_jitter` j ∈ [0, 0.5): each radius is drawn uniformly in [(1 − j) R, R] with the seed
/// (0 = monodisperse, touching neighbours; a shrunk sphere never overlaps a neighbour).
struct BccBoxSpec {
  double radius = 0.0;  ///< R [m]
  BoxRegion box{};
  bool periodic_x = false;
  bool periodic_y = false;
  double radius_jitter = 0.0;  ///< j [-]
  std::uint64_t seed = 1;
};
/// Throws std::invalid_argument (field, value, allowed range) for R ≤ 0, an empty box, a periodic
/// extent that is not a multiple n ≥ 2 of a, or j outside [0, 0.5).
SphereSet bcc_box(const BccBoxSpec& spec);

/// Rock lattice filling a vertical cylinder (triaxial sample): the box lattice of the cylinder's
/// bounding box (non-periodic) restricted to sites whose sphere lies inside the cylinder
/// (√((x − cx)² + (y − cy)²) + r ≤ radius). Same jitter rule as BccBoxSpec.
struct BccCylinderSpec {
  double radius = 0.0;  ///< particle R [m]
  CylinderRegion cylinder{};
  double radius_jitter = 0.0;
  std::uint64_t seed = 1;
};
SphereSet bcc_cylinder(const BccCylinderSpec& spec);

// ---- proppant: radius-expansion packs -----------------------------------------------------------

/// Container of a pack. For a cylinder, the mould is `mould_walls` planar walls tangent to a circle
/// of radius R_w = R_c √(π / (N tan(π/N))), i.e. a regular N-gon whose area equals π R_c² (N ≥ 24),
/// closed by two horizontal walls at z_lo and z_hi; for a box, its 6 faces; for a periodic slab, the box
/// periodic in x and y (the pack's World wraps there) between two horizontal walls at box.lo.z and
/// box.hi.z (a layer of a periodic cell). Container volume V_c is π R_c² (z_hi − z_lo) or the box volume,
/// exactly the volume enclosed by the walls (and the periods).
enum class PackContainer : std::uint8_t { kCylinder, kBox, kPeriodicSlab };

/// Radius-expansion pack (PFC style).
///
/// Solid fraction definition: φ = Σ_i (4/3) π r_i³ / V_c — whole-sphere volumes over the container
/// volume; overlaps between particles and between particles and the mould (both below
/// `overlap_tolerance` after relaxation) are not subtracted.
///
/// Procedure: (1) radii r_i are drawn uniformly in [r_min, r_max] with the seed until Σ V_i first
/// reaches φ_target V_c (the count N is the one of N or N − 1 closer to the target), then all radii
/// are scaled by s = (φ_target V_c / Σ V_i)^(1/3) (|s − 1| ≤ 1/(3N) + rounding, so φ hits the target
/// to round-off and radii may leave [r_min, r_max] by that factor); (2) the spheres are inserted at
/// random non-overlapping positions inside the container at radii s₀ r_i (`initial_scale`, random
/// sequential addition with the seed); (3) in a private World with a frictionless copy of the
/// material (μ = 0, also on the mould walls), local damping 0.7 and no gravity, radii grow in
/// `growth_stages` equal steps of the scale factor s_k = s₀ + (1 − s₀) k / K; after each step the
/// World runs until the unbalanced-force ratio is below `relax_ratio` (checked every 100 steps, at
/// most `max_steps_per_stage`); (4) at full size it relaxes until the ratio is below 0.1 relax_ratio
/// (or `max_final_steps`). A pack below its jamming fraction has no lasting force network and its
/// ratio (a few colliding pairs) stays O(1); it is at rest once the largest pair and wall overlaps
/// are below 0.01 overlap_tolerance · r_mean (negligible contact forces), which also ends a stage.
/// The pack is `converged` when it is at rest (ratio below relax_ratio, or that overlap criterion)
/// and the largest pair and wall overlaps are below overlap_tolerance · r_mean. A target above the jamming
/// fraction of the mould (measured: ≈ 0.55 for 20/40 in the 10 mm × 6 mm pillar mould, where the mould is
/// only ~5 particle diameters tall) cannot be met without overlaps: the result is then a pre-compressed pack
/// with converged = false and its max_overlap reported; the caller decides whether to accept it. The pack
/// returns positions and radii; the real material is restored by adding them to the caller's World with
/// add_spheres (so friction only acts from then on).
/// The stage count, relaxation criterion, step limits, threads and seed are the PackTuning base
/// (pack_tuning.hpp, with their defaults).
struct PackSpec : PackTuning {
  PackContainer container = PackContainer::kCylinder;
  CylinderRegion cylinder{};           ///< used when container == kCylinder
  BoxRegion box{};                     ///< used when container == kBox or kPeriodicSlab
  int mould_walls = 32;                ///< N of the polygonal cylinder mould, ≥ 24
  double r_min = 0.0;                  ///< [m]
  double r_max = 0.0;                  ///< [m], ≥ r_min
  double target_solid_fraction = 0.5;  ///< φ_target ∈ [0.05, 0.66]
  Material material{};                 ///< real material (its stiffness and density are used; μ set to 0)
  double initial_scale = 0.0;          ///< s₀; 0 = automatic: min(0.6, (0.12/φ_target)^(1/3))
  double overlap_tolerance = 0.01;     ///< largest accepted overlap / r_mean after relaxation [-]
};

/// Pack of a cylindrical proppant pillar: radius expansion in a mould of radius `radius` and height
/// `height` (axis z through the origin, base z = 0) to `solid_fraction`.
PackSpec pillar_pack_spec(double radius, double height, double r_min, double r_max, double solid_fraction,
                          const Material& proppant, const PackTuning& tuning);

/// Pack of a uniform proppant layer over a periodic square cell: radius expansion in the slab x, y ∈
/// [−side/2, side/2) (periodic), z ∈ [0, height], to `solid_fraction`.
PackSpec layer_pack_spec(double side, double height, double r_min, double r_max, double solid_fraction,
                         const Material& proppant, const PackTuning& tuning);

/// Outcome of a pack: the spheres and how well the target was met.
struct PackResult {
  SphereSet spheres;
  double container_volume = 0.0;  ///< V_c [m³]
  double solid_fraction = 0.0;    ///< φ of the returned spheres (definition above) [-]
  double max_overlap = 0.0;       ///< largest particle–particle overlap [m]
  double max_wall_overlap = 0.0;  ///< largest particle–mould overlap [m]
  double mean_radius = 0.0;       ///< [m]
  double unbalanced_ratio = 0.0;  ///< at the end [-]
  std::size_t steps = 0;          ///< total DEM steps of the expansion
  bool converged = false;         ///< relax_ratio and overlap_tolerance both met
};

/// Runs the radius expansion. Throws std::invalid_argument (field, value, allowed range) for a bad
/// spec (radii ≤ 0 or r_max < r_min, an empty container, φ_target outside [0.05, 0.66],
/// mould_walls < 24, growth_stages < 1, an invalid material).
PackResult pack_by_radius_expansion(const PackSpec& spec);

/// The planar walls of a pack's mould (see PackContainer), normals pointing inwards, with the
/// given wall friction. Cylinder: N lateral walls (first at angle 0, i.e. normal −x̂) then bottom, top.
std::vector<Wall> mould_walls(const PackSpec& spec, double friction);

// ---- adding to a World and bonding --------------------------------------------------------------

/// Adds every sphere of `set` with `material` and `flags`; returns the index of the first added
/// particle (they are contiguous: [first, first + set.size())).
std::size_t add_spheres(World& world, const SphereSet& set, std::uint16_t material,
                        std::uint8_t flags = kFlagNone);

/// What bond installation produced.
struct BondReport {
  std::size_t bonds = 0;             ///< bonds added by this call
  std::size_t particles = 0;         ///< particles of the group [first, first + count)
  std::size_t bonded_particles = 0;  ///< of those, particles with at least one bond
  double coordination = 0.0;         ///< mean bonds per particle of the group: 2·(bonds inside the
                                     ///< group) / particles (bonds to outside count once) [-]
};

/// Bonds every pair of particles in [first, first + count) whose gap d − R_A − R_B ≤ gap_tolerance
/// (World::bond_neighbours restricted to the group and, as there, to equal materials), and reports.
/// gap_tolerance ≥ 0 [m].
BondReport install_bonds(World& world, std::size_t first, std::size_t count, double gap_tolerance);

/// Mean number of touching neighbours (overlap ≥ 0, bonded or not) per particle of the group
/// [first, first + count) from World::for_each_contact after the last step (or neighbour build) [-].
double contact_coordination(const World& world, std::size_t first, std::size_t count);

}  // namespace chanfrac::dem
