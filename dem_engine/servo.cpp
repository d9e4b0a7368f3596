#include "dem_engine/servo.hpp"

#include <algorithm>

namespace chanfrac::dem {

double servo_velocity(double gain, double error, double stiffness, double dt, double max_speed) {
  double v = 0.0;
  if (stiffness > 0.0) {
    v = gain * error / (stiffness * dt);
  } else {
    v = error > 0.0 ? max_speed : (error < 0.0 ? -max_speed : 0.0);
  }
  return std::clamp(v, -max_speed, max_speed);
}

double wall_servo_velocity(const ServoSettings& s, double stress, double stiffness_sum, double dt) {
  return servo_velocity(s.relaxation * s.area, s.target_stress - stress, stiffness_sum, dt, s.max_speed);
}

void SmoothedForceServo::start(double force, double stiffness) {
  force_avg_ = force;
  stiffness_ = stiffness;
  v_ = 0.0;
}

void SmoothedForceServo::sample(double force, double stiffness) {
  force_avg_ += (force - force_avg_) * (static_cast<double>(s_.sample_steps) / s_.smoothing_steps);
  stiffness_ = stiffness;
}

double SmoothedForceServo::velocity(double target_force, double dt) {
  const double want = servo_velocity(s_.relaxation, target_force - force_avg_, stiffness_, dt, s_.max_speed);
  const double dv_max = s_.max_speed / s_.ramp_steps;
  v_ += std::clamp(want - v_, -dv_max, dv_max);
  return v_;
}

}  // namespace chanfrac::dem
