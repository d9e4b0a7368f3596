// Planar rigid walls (their stress servo: servo.hpp).
#pragma once

#include <cstddef>
#include <limits>

#include "dem_engine/servo.hpp"
#include "dem_engine/vec3.hpp"

namespace chanfrac::dem {

/// An infinite rigid plane through `point` with unit `normal` pointing towards the particles.
/// Contact with a sphere of radius R at distance d = (x − point)·n: overlap δ = R − d when positive,
/// the particle's contact law (contact_law.hpp, make_wall_contact): linear with k = series(k_particle,
/// k_wall), or Hertz–Mindlin against a rigid plane; μ = min(μ_particle, friction); shear history per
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
