// The DEM simulation object: particles, materials, bonds, walls, periodic box, neighbour search and
// the explicit time integrator. One World = one independent simulation; no global state.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "dem_engine/contact_law.hpp"
#include "dem_engine/material.hpp"
#include "dem_engine/parallel_bond.hpp"
#include "dem_engine/particles.hpp"
#include "dem_engine/vec3.hpp"
#include "dem_engine/walls.hpp"

namespace chanfrac::dem {

/// Simulation box. Periodic axes wrap at [lo, hi); non-periodic axes are unbounded (walls confine).
struct Box {
  Vec3 lo{};
  Vec3 hi{};
  std::array<bool, 3> periodic{false, false, false};
};

/// Verlet-list settings: the half list holds pairs closer than R_A + R_B + skin and is rebuilt only
/// when some particle (or wall) moved more than skin/2 since the last build.
struct NeighbourSettings {
  double skin = 0.0;  ///< absolute skin [m]; 0 = 0.15 × the largest particle diameter at build time
};

/// Global settings of a World. SI.
struct WorldSettings {
  double timestep = 0.0;       ///< Δt [s]; must be > 0 before stepping
  double local_damping = 0.7;  ///< Cundall α: F_damp,k = −α |F_k| sign(v_k) per component [-]
  ContactDamping damping{};    ///< viscous dashpots of contacts (0 = none)
  Vec3 gravity{};              ///< [m/s²]
  Box box{};
  NeighbourSettings neighbour{};
  int threads = 0;  ///< OpenMP threads for the force loops; 0 = OpenMP default
  /// The particles (in index order, i.e. after sort_particles_spatially() in space) are cut into this
  /// many contiguous blocks. Pairs inside a block add their forces directly (a block is one thread's
  /// work), pairs across blocks go through a buffer that each particle gathers afterwards. This fixes
  /// every particle's summation order, so results depend on this number and never on the thread count;
  /// more threads than blocks bring no further speed-up. Allowed range [1, 4096].
  int parallel_blocks = 4;
};

/// Which parallel-bond records exist (see World::bonds()); struct of arrays keyed by bond index.
/// `a[k] < b[k]`; `state[k]` is kIntact until the bond breaks (it is then kept with its mode).
struct BondArrays {
  std::vector<std::uint32_t> a, b;
  std::vector<BondFailureMode> state;
  std::vector<double> fn, fsx, fsy, fsz, twist, bendx, bendy, bendz;  ///< BondLoad components
  std::vector<BondParams> params;
  [[nodiscard]] std::size_t size() const { return a.size(); }
  [[nodiscard]] BondLoad load(std::size_t k) const {
    return {fn[k], {fsx[k], fsy[k], fsz[k]}, twist[k], {bendx[k], bendy[k], bendz[k]}};
  }
};

/// One bond failure event.
struct BondFailure {
  std::size_t bond = 0;  ///< index in World::bonds()
  std::size_t a = 0, b = 0;
  BondFailureMode mode = BondFailureMode::kTension;
  Vec3 position{};    ///< contact point [m]
  double time = 0.0;  ///< simulated time [s]
  std::uint64_t step = 0;
  double sigma = 0.0, tau = 0.0;  ///< peak stresses at failure [Pa]
};

/// One particle–particle interaction as seen by measurements (after the last step).
struct ContactInfo {
  std::size_t a = 0, b = 0;
  Vec3 branch{};         ///< centre of B minus centre of A, periodic image resolved [m]
  Vec3 normal{};         ///< unit branch vector
  double overlap = 0.0;  ///< R_A + R_B − |branch| [m] (negative = gap)
  Vec3 force{};          ///< total force on B from A (contact + intact bond) [N]; −force acts on A
  bool touching = false;
  bool bonded = false;  ///< an intact bond joins the pair
  /// Normal tangent stiffness of the contact dF_n/dδ (contact_normal_stiffness; k_n for a linear
  /// contact) if touching, else 0 [N/m].
  double normal_stiffness = 0.0;
};

/// One wall–particle contact (after the last step).
struct WallContactInfo {
  std::size_t wall = 0, particle = 0;
  Vec3 point{};  ///< contact point on the wall [m]
  Vec3 force{};  ///< force on the particle [N]
  double overlap = 0.0;
};

/// Progress report of World::run.
struct Progress {
  std::uint64_t step = 0;      ///< World::step_count()
  double time = 0.0;           ///< simulated time [s]
  std::size_t steps_done = 0;  ///< steps of this run() call
  std::size_t steps_requested = 0;
};
/// Return false to stop the run early.
using ProgressCallback = std::function<bool(const Progress&)>;

/// A DEM simulation (spheres, linear or Hertz–Mindlin contacts, parallel bonds, planar walls, periodic box).
///
/// Time integration (per step, leapfrog as in PFC): forces at x(t) with velocities v(t − Δt/2);
/// v(t + Δt/2) = v(t − Δt/2) + (F + F_damp)/m̃ Δt, x(t + Δt) = x(t) + v(t + Δt/2) Δt, same for spin
/// with Ĩ (spheres: no gyroscopic term); m̃ = density_scale·m. Results do not depend on the number of
/// threads: pair forces are computed into per-pair slots and every particle sums its own pairs in a
/// fixed order.
class World {
 public:
  World(WorldSettings settings, std::vector<Material> materials);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  /// Deep copy (all state incl. histories); the copy continues bitwise-identically.
  [[nodiscard]] World clone() const;

  [[nodiscard]] const WorldSettings& settings() const;
  void set_timestep(double dt);
  void set_local_damping(double alpha);
  void set_gravity(const Vec3& g);
  void set_contact_damping(const ContactDamping& d);
  void set_threads(int threads);
  [[nodiscard]] const std::vector<Material>& materials() const;

  // ---- particles ---------------------------------------------------------------------------------
  /// Adds a sphere (mass and inertia from the material density) and returns its index.
  std::size_t add_particle(const Vec3& position, double radius, std::uint16_t material,
                           std::uint8_t flags = kFlagNone);
  /// Changes a radius (mass, inertia updated, neighbour list invalidated). Used by radius expansion.
  void set_radius(std::size_t i, double radius);
  /// Direct access. After moving particles by hand or changing radii/masses, call invalidate_neighbours().
  [[nodiscard]] ParticleState& particles();
  [[nodiscard]] const ParticleState& particles() const;
  /// Removes the particles for which `remove(i)` is true; bonds and walls' driven sets are remapped,
  /// bonds touching removed particles are dropped. Returns the number removed.
  std::size_t remove_particles(const std::function<bool(std::size_t)>& remove);
  /// Renumbers the particles in cell order (spatially close particles get close indices), as LAMMPS's
  /// atom sorting does, so that the force loops stay in cache. Bonds, walls' driven particles and contact
  /// histories follow; earlier BondFailure records keep the old indices. Call it after building a
  /// specimen and before storing particle indices. Returns old index of each new index.
  std::vector<std::size_t> sort_particles_spatially();
  /// Forces a neighbour rebuild at the next step.
  void invalidate_neighbours();
  /// Sets the displacement reference x0 = current unwrapped position for all particles.
  void reset_displacement_reference();
  /// Unwrapped displacement from the reference [m].
  [[nodiscard]] Vec3 displacement(std::size_t i) const;

  // ---- bonds -------------------------------------------------------------------------------------
  /// Installs a parallel bond between a and b (params from their materials); returns its index.
  std::size_t add_bond(std::size_t a, std::size_t b);
  /// Bonds every pair whose gap R_A + R_B − overlap ≤ gap_tolerance [m] (touching pairs included)
  /// and for which accept(a, b) is true (default: same material). Returns the number added.
  std::size_t bond_neighbours(double gap_tolerance,
                              const std::function<bool(std::size_t, std::size_t)>& accept = {});
  [[nodiscard]] const BondArrays& bonds() const;
  [[nodiscard]] const std::vector<BondFailure>& bond_failures() const;
  [[nodiscard]] std::size_t intact_bond_count() const;
  [[nodiscard]] std::size_t tensile_failure_count() const;
  [[nodiscard]] std::size_t shear_failure_count() const;

  // ---- walls -------------------------------------------------------------------------------------
  std::size_t add_wall(const Wall& wall);
  [[nodiscard]] std::size_t wall_count() const;
  /// Mutable wall (change target stress, velocity, ...). Moving `point` by hand: invalidate_neighbours().
  [[nodiscard]] Wall& wall(std::size_t w);
  [[nodiscard]] const Wall& wall(std::size_t w) const;
  [[nodiscard]] const WallState& wall_state(std::size_t w) const;

  // ---- stepping ----------------------------------------------------------------------------------
  void step();
  void step(std::size_t n);
  /// Runs up to `steps` steps, calling `progress` every `report_every` steps (and at the end);
  /// stops early when it returns false. Returns the number of steps run.
  std::size_t run(std::size_t steps, const ProgressCallback& progress = {}, std::size_t report_every = 1000);
  [[nodiscard]] double time() const;
  [[nodiscard]] std::uint64_t step_count() const;

  // ---- estimates and measurements ---------------------------------------------------------------
  /// Critical time step min_i min(√(m̃_i/K_i), √(Ĩ_i/K_rot,i)) over particles, with K_i the sum of the
  /// normal stiffnesses k_n + k̄_n A of the pairs in the neighbour list (touching or within the skin)
  /// and wall contacts, K_rot,i = Σ (k_s d² + k̄_s A d² + k̄_n I + k̄_s J), d the lever arm [s].
  /// Builds the neighbour list if needed. Infinite if no particle has a neighbour.
  [[nodiscard]] double critical_timestep();
  /// Density scaling for quasi-static runs: sets density_scale_i = max(1, (Δt_target/Δt_crit,i)²)
  /// so every particle is stable at Δt_target (same K as critical_timestep). Returns max factor.
  /// keep_larger: never lower a particle's factor (density_scale_i = max(current, new)). A particle that
  /// lost its neighbours since the last call (a rock grain torn out of a bonded plate) then keeps the
  /// inertia it had, and stays stable if it meets neighbours again, up to the stiffness it had at an
  /// earlier call, before the next call.
  double apply_density_scaling(double target_dt, bool keep_larger = false);
  /// mean_i |F_i| / mean_c |F_c|: unbalanced force over free particles vs. force magnitude over the
  /// touching contacts, intact bonds and wall contacts (last step). 0 if there is no contact force.
  [[nodiscard]] double unbalanced_force_ratio() const;
  /// Number of touching particle pairs (bonded or not) and wall contacts are excluded.
  [[nodiscard]] std::size_t contact_count() const;
  /// Visits every pair of the neighbour list (touching or not) after the last step.
  void for_each_contact(const std::function<void(const ContactInfo&)>& visit) const;
  void for_each_wall_contact(const std::function<void(const WallContactInfo&)>& visit) const;
  [[nodiscard]] Vec3 linear_momentum() const;   ///< Σ m v (physical masses) [kg m/s]
  [[nodiscard]] Vec3 angular_momentum() const;  ///< Σ (x × m v + I ω) about the origin
  [[nodiscard]] double kinetic_energy() const;  ///< ½ Σ (m v² + I ω²) [J]
  [[nodiscard]] std::size_t neighbour_rebuilds() const;
  /// Largest distance a particle has moved since the last neighbour build (the drift of the list's skin/2
  /// test, for the positions after the last step or build) [m]; +inf while a rebuild is pending (particles
  /// moved by hand, radii or inertia changed, or a drift beyond skin/2), which the next step (or
  /// stiffness estimate) does and neighbour_rebuilds() then counts. So between two builds no particle is
  /// farther than drift_bound() from its reference_z() (FractureFaces keeps its near-face list by that).
  [[nodiscard]] double drift_bound() const;
  /// z of particle i at the last neighbour build (the reference of drift_bound()) [m].
  [[nodiscard]] double reference_z(std::size_t i) const;
  /// Minimum-image vector b − a for the box [m].
  [[nodiscard]] Vec3 separation(std::size_t a, std::size_t b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  explicit World(std::unique_ptr<Impl> impl);
};

}  // namespace chanfrac::dem
