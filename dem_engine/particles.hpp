// Particle state of the DEM: a struct of arrays, one std::vector per component, indexed by std::size_t.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem_engine/vec3.hpp"

namespace chanfrac::dem {

/// Bit flags of a particle's group membership (ParticleState::flags).
enum ParticleFlag : std::uint8_t {
  kFlagNone = 0,
  kFlagFixed = 1U << 0,    ///< not integrated: position, velocity and spin stay as set by the caller
  kFlagDriven = 1U << 1,   ///< moves rigidly with wall `driver[i]` (no spin); its force counts on that wall
  kFlagTracked = 1U << 2,  ///< marked for measurements (e.g. plate surface particles); no effect on dynamics
};

/// Spheres as a struct of arrays. All SI: m, m/s, rad/s, N, N·m, kg, kg·m².
///
/// `mass` and `inertia` are the physical values (m = ρ 4/3 π R³, I = 2/5 m R²); the integrator uses
/// `density_scale[i] * mass[i]` and `density_scale[i] * inertia[i]` (density scaling for quasi-static
/// runs, PFC style; 1 = physical). `fx..tz` hold, after each step, the resultant contact + bond + wall +
/// applied + gravity force and torque (without local damping): the "unbalanced" force. `ext_*` are
/// caller-applied loads that persist across steps. `x0..z0` are reference positions for displacement
/// output; `image_*` count periodic wraps so that the unwrapped position is x + image_x·L_x.
struct ParticleState {
  std::vector<double> x, y, z;                          ///< position [m]
  std::vector<double> vx, vy, vz;                       ///< velocity [m/s]
  std::vector<double> wx, wy, wz;                       ///< angular velocity [rad/s]
  std::vector<double> fx, fy, fz;                       ///< resultant force of the last step [N]
  std::vector<double> tx, ty, tz;                       ///< resultant torque of the last step [N·m]
  std::vector<double> ext_fx, ext_fy, ext_fz;           ///< applied force, persistent [N]
  std::vector<double> ext_tx, ext_ty, ext_tz;           ///< applied torque, persistent [N·m]
  std::vector<double> radius;                           ///< [m]
  std::vector<double> mass;                             ///< physical mass [kg]
  std::vector<double> inertia;                          ///< physical moment of inertia [kg·m²]
  std::vector<double> density_scale;                    ///< inertial scaling factor (≥ 1 when scaled) [-]
  std::vector<std::uint16_t> material;                  ///< index into the World's material list
  std::vector<std::uint8_t> flags;                      ///< ParticleFlag bits
  std::vector<std::int32_t> driver;                     ///< wall index for kFlagDriven particles, else -1
  std::vector<double> x0, y0, z0;                       ///< reference position for displacement [m]
  std::vector<std::int32_t> image_x, image_y, image_z;  ///< periodic wrap counters

  [[nodiscard]] std::size_t size() const { return x.size(); }
  [[nodiscard]] Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  [[nodiscard]] Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  [[nodiscard]] Vec3 spin(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }
  [[nodiscard]] Vec3 force(std::size_t i) const { return {fx[i], fy[i], fz[i]}; }
  [[nodiscard]] Vec3 torque(std::size_t i) const { return {tx[i], ty[i], tz[i]}; }
  [[nodiscard]] bool has(std::size_t i, ParticleFlag f) const { return (flags[i] & f) != 0; }
  void set_velocity(std::size_t i, const Vec3& v) {
    vx[i] = v.x;
    vy[i] = v.y;
    vz[i] = v.z;
  }
  void set_spin(std::size_t i, const Vec3& w) {
    wx[i] = w.x;
    wy[i] = w.y;
    wz[i] = w.z;
  }
  void set_applied_force(std::size_t i, const Vec3& f) {
    ext_fx[i] = f.x;
    ext_fy[i] = f.y;
    ext_fz[i] = f.z;
  }
  void set_applied_torque(std::size_t i, const Vec3& t) {
    ext_tx[i] = t.x;
    ext_ty[i] = t.y;
    ext_tz[i] = t.z;
  }

  /// Appends one particle (all other fields zero / defaults) and returns its index.
  std::size_t push_back(const Vec3& pos, double radius_m, double mass_kg, double inertia_kgm2,
                        std::uint16_t material_id);
  /// Removes every particle.
  void clear();
};

}  // namespace chanfrac::dem
