// The stress servo of a platen, once, with its two modes:
//   - per wall, every step (World): the PFC servo on the wall's own measured stress and contacts;
//   - smoothed face-force servo (channel cell): the same gain law on a force that is sampled every few
//     steps and averaged exponentially, with the platen's velocity ramped, so that a servo on a glued,
//     vibrating plate does not excite (and then feed on) the plate's own vibration.
#pragma once

#include <cstddef>

namespace chanfrac::dem {

/// The PFC servo gain law: the platen's normal velocity (positive = towards the particles)
///   v = g e / (K Δt),  clamped to ±v_max,
/// with e the error (target − measured; a stress [Pa] with g = α A, or a force [N] with g = α), K the sum
/// of the normal stiffnesses of the contacts that carry the measured load [N/m], α ∈ (0, 1] the
/// relaxation factor. With K = 0 (nothing touches) the platen moves at v_max in the direction of e (0
/// for e = 0). [m/s]
double servo_velocity(double gain, double error, double stiffness, double dt, double max_speed);

/// Stress servo of a wall (World, each step): v = servo_velocity(α A, σ_target − σ_measured, Σ k_n, Δt,
/// max_speed), σ_measured = (force of the particles on the wall)·(−n)/A (compression positive), Σ k_n of
/// the wall's current contacts (and of the contacts of its driven particles with the rest).
struct ServoSettings {
  bool enabled = false;
  double target_stress = 0.0;  ///< σ_target, compression positive [Pa]
  double area = 0.0;           ///< A over which the wall force is averaged [m²]
  double relaxation = 0.5;     ///< α [-]
  double max_speed = 1.0;      ///< velocity limit [m/s]
};

/// Normal velocity of a wall's servo for its measured stress and contact stiffness (ServoSettings).
double wall_servo_velocity(const ServoSettings& s, double stress, double stiffness_sum, double dt);

/// Smoothed face-force servo (the channel cell's platen, driven by hand between World steps):
///   every `sample_steps` steps the caller passes a fresh force sample F and F̄ ← F̄ + (F − F̄) s/τ_s
///   (exponential average over smoothing_steps τ_s); each step the wanted velocity is
///   v* = servo_velocity(α, F_target − F̄, K, Δt, v_max) with K the stiffness of the latest sample, and the
///   platen's velocity moves towards v* by at most v_max/ramp_steps.
struct SmoothedServoSettings {
  double relaxation = 0.2;        ///< α [-]
  double max_speed = 0.5;         ///< v_max [m/s]
  std::size_t sample_steps = 5;   ///< steps between force samples
  double smoothing_steps = 20.0;  ///< τ_s of the exponential average [steps]
  double ramp_steps = 100.0;      ///< steps to change the velocity by v_max
};

class SmoothedForceServo {
 public:
  explicit SmoothedForceServo(const SmoothedServoSettings& s) : s_(s) {}
  /// Starts a stage at rest with F̄ = the first sample.
  void start(double force, double stiffness);
  /// True when the servo wants a sample before step number `step` of the stage (0, s, 2s, ...).
  [[nodiscard]] bool wants_sample(std::size_t step) const { return step % s_.sample_steps == 0; }
  /// Feeds a sample (force compression positive [N], Σ k_n of its contacts [N/m]).
  void sample(double force, double stiffness);
  /// The platen's velocity for the next step [m/s] (positive = closing).
  double velocity(double target_force, double dt);
  [[nodiscard]] double smoothed_force() const { return force_avg_; }

 private:
  SmoothedServoSettings s_;
  double force_avg_ = 0.0;
  double stiffness_ = 0.0;
  double v_ = 0.0;
};

}  // namespace chanfrac::dem
