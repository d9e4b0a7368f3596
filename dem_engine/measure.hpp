// Measurements on a DEM specimen (DESIGN.md §5 "Measurements"): porosity from measurement spheres
// with exact sphere–sphere intersection volumes (not centre counting), the paper's 81-sphere layout in
// a pillar (Fig. 7), pillar height and spreading, and platen/wall stresses.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "dem_engine/particles.hpp"
#include "dem_engine/vec3.hpp"
#include "dem_engine/world.hpp"

namespace chanfrac::dem {

/// Volume of the intersection of two spheres of radii R and r whose centres are d apart [m³]:
///   d ≥ R + r:            0
///   d ≤ |R − r|:          (4/3) π min(R, r)³   (the smaller sphere is inside the larger)
///   otherwise (lens):     π (R + r − d)² (d² + 2 d r − 3 r² + 2 d R + 6 r R − 3 R²) / (12 d)
/// (the sum of the two spherical caps cut by the radical plane). Throws std::invalid_argument for
/// negative radii or d.
double sphere_intersection_volume(double big_r, double small_r, double d);

/// A measurement sphere (centre, radius) [m].
struct MeasurementSphere {
  Vec3 centre{};
  double radius = 0.0;
};

/// Selects which particles count as solid (e.g. the pillar's proppant); empty = all particles.
using ParticleFilter = std::function<bool(std::size_t)>;

/// Solid volume inside one measurement sphere: Σ_i V∩(sphere, particle i) over the selected
/// particles, including every periodic image of a particle (Box::periodic axes, period hi − lo) that
/// reaches the sphere [m³]. Particle–particle overlaps are counted twice (they are small in a relaxed
/// specimen). The sphere must be smaller than half of every periodic period (else
/// std::invalid_argument).
double solid_volume_in_sphere(const ParticleState& particles, const Box& box, const MeasurementSphere& s,
                              const ParticleFilter& filter = {});

/// Porosity of one sphere: 1 − solid volume / ((4/3) π R_s³) [-].
double sphere_porosity(const ParticleState& particles, const Box& box, const MeasurementSphere& s,
                       const ParticleFilter& filter = {});

/// Porosity over a set of measurement spheres.
struct PorosityMeasurement {
  std::vector<double> per_sphere;  ///< porosity of each sphere [-]
  double mean = 0.0;               ///< arithmetic mean of per_sphere [-]
  double pooled = 0.0;             ///< 1 − Σ solid / Σ sphere volume (equal to mean for equal radii) [-]
  double stddev = 0.0;             ///< sample standard deviation of per_sphere (0 for one sphere) [-]
};
PorosityMeasurement measure_porosity(const ParticleState& particles, const Box& box,
                                     const std::vector<MeasurementSphere>& spheres,
                                     const ParticleFilter& filter = {});
/// Same, on a World (its particles and box).
PorosityMeasurement measure_porosity(const World& world, const std::vector<MeasurementSphere>& spheres,
                                     const ParticleFilter& filter = {});

/// Void fraction of the union of the selected particles in each measurement sphere, sampled on a
/// regular grid of `points_per_diameter` points along each axis of the sphere's bounding cube (the
/// points inside the sphere count; 16 gives ≈ 2145 points, ~1 % resolution). Unlike the lens-volume
/// sum it does not count particle–particle overlaps twice, so it stays in [0, 1] when soft particles
/// overlap heavily (the paper's proppant under 50 MPa). Periodic axes of the World's box count every
/// image of a particle that reaches the sphere (the sphere must be smaller than half of every periodic
/// period). std::invalid_argument for points_per_diameter < 2 or a bad sphere radius.
/// mean/pooled/stddev as in PorosityMeasurement.
PorosityMeasurement measure_union_porosity(const World& world, const std::vector<MeasurementSphere>& spheres,
                                           const ParticleFilter& filter = {}, int points_per_diameter = 16);

/// Layout of the paper's 81 measurement spheres in a cylindrical pillar (Fig. 7), documented here:
/// 27 positions in top view × 3 layers. Top view: the axis, a ring of 8 at ρ₁ = ½ ρ₂ and a ring of
/// 18 at ρ₂ = r_p − r_s (angles 2πk/8 and 2πk/18 + π/18), so every sphere lies inside the pillar's
/// footprint. Layers at z = z_bottom + (k + ½) h / 3, k = 0, 1, 2, over the pillar's current height h.
/// Sphere radius r_s = min(requested_radius, r_p / 3, fit_height / 6): the paper's choice (7 × the
/// particle size) can exceed the closed aperture, so the radius is clamped so that the three layers
/// fit inside `fit_height` (pass the smallest height the pillar will have, e.g. the final aperture, to
/// keep the same spheres over all stages) and the outer ring stays inside the pillar.
struct PillarSphereLayout {
  double centre_x = 0.0;
  double centre_y = 0.0;
  double pillar_radius = 0.0;     ///< r_p [m]
  double z_bottom = 0.0;          ///< [m]
  double height = 0.0;            ///< current pillar height h [m]
  double requested_radius = 0.0;  ///< e.g. 7 × mean particle radius [m]
  double fit_height = 0.0;        ///< height the layers must fit in; 0 = height [m]
};
/// The 81 spheres (27 per layer, layer by layer, axis first). Throws std::invalid_argument for
/// non-positive radius or heights.
std::vector<MeasurementSphere> pillar_measurement_spheres(const PillarSphereLayout& layout);
/// The clamped sphere radius r_s of the layout [m].
double pillar_measurement_radius(const PillarSphereLayout& layout);

/// Geometry of a roughly cylindrical group of particles about the vertical axis through (cx, cy).
struct PillarGeometry {
  double z_min = 0.0;        ///< min (z − r) [m]
  double z_max = 0.0;        ///< max (z + r) [m]
  double height = 0.0;       ///< z_max − z_min [m]
  double mean_radius = 0.0;  ///< volume-weighted equivalent radius √(2 ⟨ρ²⟩) (exact for a uniform
                             ///< solid cylinder: ⟨ρ²⟩ = R²/2), ρ the distance of a centre from the axis [m]
  double max_radius = 0.0;  ///< max (ρ + r) [m]
  std::size_t particles = 0;
};
/// Throws std::invalid_argument if the filter selects no particle.
PillarGeometry measure_pillar_geometry(const ParticleState& particles, double centre_x, double centre_y,
                                       const ParticleFilter& filter = {});

/// Compressive normal stress on a wall: force of the particles on the wall projected on −n, over
/// `area` (compression positive) [Pa]. Throws std::invalid_argument for area ≤ 0.
double wall_normal_stress(const World& world, std::size_t wall, double area);

}  // namespace chanfrac::dem
