// Fracture faces on an elastic half-space (DESIGN.md §10 "Rock as an elastic half-space";
// docs/rock-face.md): each face is a plane z = z̄ over the periodic cell whose normal displacement u(x, y)
// follows from the face pressure through a HalfSpace. The mean height z̄ (the q = 0 mode) is the
// caller's: the bottom face keeps its mean, the top face's mean is moved by the stress servo.
//
// Face height (bilinear in the grid node values, periodic): bottom face (rock below, normal +z)
// h(x, y) = z̄ − u(x, y); top face (rock above, normal −z) h = z̄ + u (u > 0 into the rock).
// Grid node (i_x, i_y) sits at (x_0 + i_x h, y_0 + i_y h), h = l/n; each node is the centre of one
// half-space element.
//
// Grain–face contact: a grain of radius R whose centre is at distance d = s (z − h(x, y)) from the face
// (s = ±1 the face normal) overlaps it by δ = R − d; the normal is the face normal (the face slope,
// |∇u| ~ 1e-3, is neglected). The contact is the linear law of contact_law.hpp with the grain's own
// stiffnesses k_n = particle_normal_stiffness, k_s = particle_shear_stiffness (the rock's compliance is
// in u) and μ = contact_friction(grain, rock); shear history per (face, grain); the World's viscous
// contact damping applies as at its walls. Force on the grain f = F_n n + F_s, torque −d n × F_s.
//
// Coupling (FractureFaces::apply, once before every World::step): the face forces are written as the
// grains' applied loads (ParticleState ext_f*, ext_t*, which the World adds to their resultant); each
// contact's F_n is spread bilinearly onto the four grid nodes around the grain's (x, y) (the adjoint of
// the height interpolation) and summed over the steps since the last face update. Every
// `update_interval` steps the face pressure p = ΣF_n w / (steps h²) gives the target u* = K p (zero mean)
// and the face relaxes, u ← u + ω (u* − u). At equilibrium the face force balances σ l².
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem_engine/half_space.hpp"
#include "dem_engine/material.hpp"
#include "dem_engine/vec3.hpp"

namespace chanfrac::dem {

class World;

/// Rock model of the channel cell (ChannelCellSpec::rock_model).
enum class RockModel { kBondedParticles, kHalfSpace };

/// Settings of the half-space rock (resolution: grid, update_interval, relaxation). SI.
struct HalfSpaceRock {
  double modulus = 32e9;             ///< E [Pa]
  double poisson = 0.25;             ///< ν [-]
  std::size_t grid = 64;             ///< nodes per cell side, even [-]
  std::size_t update_interval = 10;  ///< steps between face updates [-]
  double relaxation = 0.5;           ///< ω of u ← u + ω (u* − u), (0, 1] [-]
  HalfSpaceKernel kernel = HalfSpaceKernel::kLoveElement;
};

/// Checks the settings; throws std::invalid_argument naming the field, its value and the range.
void validate(const HalfSpaceRock& rock);

/// One face.
struct RockFaceSpec {
  double side = 0.0;         ///< l [m]
  double origin_x = 0.0;     ///< x of grid node (0, 0) [m]
  double origin_y = 0.0;     ///< y of grid node (0, 0) [m]
  double mean_height = 0.0;  ///< initial z̄ [m]
  bool facing_up = true;     ///< true: rock below, normal +z (bottom face); false: top face
  HalfSpaceRock rock{};
  Material material{};  ///< the rock's friction (contact_friction with the grain's)
};

/// Totals of the last contact evaluation of a face.
struct FaceLoadTotals {
  double force = 0.0;      ///< Σ F_n on the rock [N] (compression positive)
  double stiffness = 0.0;  ///< Σ k_n of the touching contacts [N/m]
  std::size_t contacts = 0;
};

class RockFace {
 public:
  explicit RockFace(const RockFaceSpec& spec);

  [[nodiscard]] const RockFaceSpec& spec() const { return spec_; }
  [[nodiscard]] std::size_t grid() const { return n_; }
  [[nodiscard]] double spacing() const { return h_; }
  [[nodiscard]] double normal_sign() const { return spec_.facing_up ? 1.0 : -1.0; }
  [[nodiscard]] double mean_height() const { return mean_; }
  void set_mean_height(double z) { mean_ = z; }
  [[nodiscard]] double velocity() const { return velocity_; }
  /// Normal velocity of the mean plane (z component) [m/s]; advance() moves z̄ by velocity Δt.
  void set_velocity(double vz) { velocity_ = vz; }
  void advance(double dt) { mean_ += velocity_ * dt; }

  /// Face height at (x, y) (periodic, bilinear in the node values) [m].
  [[nodiscard]] double height(double x, double y) const;
  /// Face height at grid node (i_x, i_y) [m].
  [[nodiscard]] double node_height(std::size_t ix, std::size_t iy) const {
    return mean_ - normal_sign() * u_[iy * n_ + ix];
  }
  [[nodiscard]] Vec3 node_position(std::size_t ix, std::size_t iy) const;
  /// Highest / lowest point of the face (the node extremes) [m].
  [[nodiscard]] double max_height() const;
  [[nodiscard]] double min_height() const;
  /// Displacement into the rock u at the nodes [m] and the pressure of the last update [Pa].
  [[nodiscard]] const std::vector<double>& displacement() const { return u_; }
  [[nodiscard]] const std::vector<double>& pressure() const { return p_; }
  /// max |u* − u| at the last update [m] (0 before the first).
  [[nodiscard]] double residual() const { return residual_; }
  [[nodiscard]] const FaceLoadTotals& totals() const { return totals_; }

  /// Force and torque of this face on grain i of `world` (added to f, t), shear history updated, the
  /// normal force accumulated for the next update. `slot` indexes this face's history (one per grain).
  void contact(const World& world, std::size_t i, std::size_t slot, Vec3& f, Vec3& t);
  /// Starts a new contact evaluation (clears totals; resizes the history to `grains` slots).
  void begin(std::size_t grains);
  /// Solves the half-space for the pressure accumulated since the last update and relaxes u.
  void update();

 private:
  RockFaceSpec spec_;
  HalfSpace half_space_;
  std::size_t n_ = 0;
  double h_ = 0.0;
  double mean_ = 0.0;
  double velocity_ = 0.0;
  std::vector<double> u_, p_, force_sum_;
  std::size_t accumulated_steps_ = 0;
  double residual_ = 0.0;
  double u_min_ = 0.0, u_max_ = 0.0;  ///< extremes of u_, kept by update()
  std::vector<Vec3> shear_;
  FaceLoadTotals totals_{};
  /// Bilinear cell of (x, y): lower-left node and weights.
  struct Stencil {
    std::size_t i0, i1, j0, j1;
    double fx, fy;
  };
  [[nodiscard]] Stencil stencil(double x, double y) const;
};

/// The two faces of a fracture and their coupling to a World's grains.
class FractureFaces {
 public:
  /// `grains`: the particle indices that touch the faces (the proppant), fixed for the run.
  FractureFaces(const RockFaceSpec& bottom, const RockFaceSpec& top, std::vector<std::size_t> grains);

  [[nodiscard]] RockFace& bottom() { return bottom_; }
  [[nodiscard]] RockFace& top() { return top_; }
  [[nodiscard]] const RockFace& bottom() const { return bottom_; }
  [[nodiscard]] const RockFace& top() const { return top_; }

  /// Before World::step(): sets every grain's applied force and torque to the faces' contact loads and
  /// updates the faces every update_interval calls. Only the grains of the near-face list are visited
  /// (see reach_size()); the others carry no face load, and their applied loads stay zero.
  void apply(World& world);
  /// The near-face list: the grains whose centre was within `reach_margin()` + d of touching range (z − R
  /// below the bottom face's highest point, or z + R above the top face's lowest) at the World's last
  /// neighbour build (World::reference_z), d = World::drift_bound() when the list was built; in grain
  /// order. It is rebuilt when it may miss a grain: when World::drift_bound() plus how far the two face
  /// extremes moved towards the grains since the list's build reaches margin + d, or when the World has
  /// a new drift reference. One FractureFaces serves one World; particles moved by hand must be followed
  /// by World::invalidate_neighbours(), as for the World itself.
  [[nodiscard]] const std::vector<std::uint32_t>& reach() const { return reach_.grains; }  ///< into grains
  [[nodiscard]] std::size_t reach_size() const { return reach_.grains.size(); }
  [[nodiscard]] std::size_t reach_rebuilds() const { return reach_.rebuilds; }
  [[nodiscard]] double reach_margin() const { return reach_.margin; }
  /// Margin of the near-face list [m]; 0 (the default) = 0.3 × the largest grain radius at the first
  /// apply() (the World's default skin). Takes effect at the list's next build.
  void set_reach_margin(double margin) { reach_margin_ = margin; }
  /// After World::step(): moves the mean planes by their velocities over Δt.
  void advance(double dt);
  /// Density scaling with the face contacts: World::apply_density_scaling(target_dt, keep_larger) on the
  /// World's own stiffness, then every grain that has come within a diameter of a face (sticky) gets
  /// Δt² max(k_n/m, k_s R²/I) more on its factor (its face contact's stiffness). Returns the largest factor.
  double apply_density_scaling(World& world, double target_dt, bool keep_larger);
  /// Critical step with the face contacts: 1/√(1/Δt_world² + max_i max(k_n/m̃, k_s R²/Ĩ)) over the grains [s].
  [[nodiscard]] double critical_timestep(World& world) const;

 private:
  RockFace bottom_, top_;
  std::vector<std::size_t> grains_;
  std::vector<double> base_scale_;  ///< the World's own density factor of each grain
  std::vector<char> near_face_;
  std::size_t calls_ = 0;
  double reach_margin_ = 0.0;
  struct Reach {
    std::vector<std::uint32_t> grains;     ///< indices into grains_, ascending
    double margin = 0.0;                   ///< [m]
    double extent = 0.0;                   ///< margin + World::drift_bound() at the build [m]
    double bottom_hi = 0.0, top_lo = 0.0;  ///< face extremes at the build [m]
    std::size_t world_builds = 0;          ///< World::neighbour_rebuilds() at the build
    const World* world = nullptr;          ///< nullptr: not built
    std::size_t rebuilds = 0;
  } reach_;
  [[nodiscard]] bool reach_valid(const World& world, double bottom_hi, double top_lo) const;
  void build_reach(World& world, double bottom_hi, double top_lo);
};

/// Face-based apertures of a channel cell (the cell centre at x = y = 0, channel lines x, y = ±l/2).
struct FaceGapSample {
  double distance = 0.0;  ///< from the pillar axis along the centre lines [m]
  double gap = 0.0;       ///< [m]
  std::size_t samples = 0;
};
struct FaceApertures {
  double channel = 0.0;                ///< mean gap over the nodes on the channel lines [m]
  double pillar = 0.0;                 ///< gap at the pillar axis [m]
  std::vector<FaceGapSample> profile;  ///< along x = 0 and y = 0, bins of one node spacing
  double slab_bottom = 0.0;            ///< highest bottom-face node within the pillar radius [m]
  double slab_top = 0.0;               ///< lowest top-face node within the pillar radius [m]
};
/// Requires both faces on the same grid with node (0, 0) on the cell corner (−l/2, −l/2).
FaceApertures measure_face_apertures(const FractureFaces& faces, double pillar_radius);

}  // namespace chanfrac::dem
