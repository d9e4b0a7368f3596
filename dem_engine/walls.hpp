// Planar rigid walls and their PFC-style stress servo.
#pragma once

#include <cstddef>
#include <limits>

#include "dem_engine/vec3.hpp"

namespace chanfrac::dem {

/// Stress servo of a wall (PFC style). Each step the wall's normal velocity is
///   v_n = G (σ_target − σ_measured),  G = α A / (Σ k_n Δt)   [m/s]
/// clamped to ±max_speed, where σ_measured = (force of the particles on the wall)·(−n)/A (compression
/// positive), Σ k_n the sum of the normal stiffnesses of the wall's current contacts and α ∈ (0, 1]
/// the relaxation factor. With no contacts the wall moves at max_speed towards the particles.
struct ServoSettings {
  bool enabled = false;
  double target_stress = 0.0;  ///< σ_target, compression positive [Pa]
  double area = 0.0;           ///< A over which the wall force is averaged [m²]
  double relaxation = 0.5;     ///< α [-]
  double max_speed = 1.0;      ///< velocity limit [m/s]
};

/// An infinite rigid plane through `point` with unit `normal` pointing towards the particles.
/// Contact with a sphere of radius R at distance d = (x − point)·n: overlap δ = R − d when positive,
/// linear law with k = series(k_particle, k_wall) and μ = min(μ_particle, friction), shear history per
/// (wall, particle) pair. The wall translates with `velocity` unless the servo drives it along n
/// (then the servo sets the normal component each step and the tangential part of `velocity` is kept).
struct Wall {
  Vec3 point{};
  Vec3 normal{0.0, 0.0, 1.0};
  Vec3 velocity{};
  double kn = std::numeric_limits<double>::infinity();  ///< wall-side normal stiffness [N/m]
  double ks = std::numeric_limits<double>::infinity();  ///< wall-side shear stiffness [N/m]
  double friction = 0.5;                                ///< wall μ [-]
  ServoSettings servo{};
};

/// What the particles did to a wall during the last step.
struct WallState {
  Vec3 force{};                ///< total force of the particles (and driven particles) on the wall [N]
  double stiffness_sum = 0.0;  ///< Σ k_n of its contacts [N/m]
  std::size_t contacts = 0;    ///< number of touching particles
  double stress = 0.0;         ///< force·(−n)/servo.area, compression positive (0 if area is 0) [Pa]
  Vec3 displacement{};         ///< accumulated translation since the wall was added [m]
};

}  // namespace chanfrac::dem
