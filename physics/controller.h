#pragma once
// The robots' velocity actuation: a desired velocity towards a target point, and the force that
// reaches it within the acceleration limit. Pure functions of their arguments (no Box2D types).
#include <algorithm>
#include <cmath>

#include "core/scenario.h"

namespace fieldcov::physics {

/// Limits and gains of the approach law.
struct ApproachLaw {
  double max_speed = 1.0;       ///< m/s
  double max_accel = 2.0;       ///< m/s^2
  double brake_fraction = 0.5;  ///< share of max_accel planned for braking (slack for the loop)
  double gain = 4.0;            ///< 1/s: speed per metre of distance close to the target
};

/// Desired velocity (m/s) for a robot `to_target` metres from its target: along to_target with
/// speed min(max_speed, sqrt(2 brake_fraction max_accel d), gain d), so it brakes in time and
/// settles without overshoot. Inline: called for every robot at every physics step.
inline core::Point approach_velocity(const core::Point& to_target, const ApproachLaw& law) {
  const double d = to_target.norm();
  if (d == 0.0) return core::Point::Zero();
  const double speed = std::min(
      {law.max_speed, std::sqrt(2.0 * law.brake_fraction * law.max_accel * d), law.gain * d});
  return to_target * (speed / d);
}

/// Force (N) that brings a body of `mass` kg from velocity `v` to `v_des` (m/s) in one step of
/// `dt` seconds, its magnitude capped at mass * max_accel: F = m clamp((v_des - v) / dt).
inline core::Point actuator_force(double mass, const core::Point& v, const core::Point& v_des,
                                  double dt, double max_accel) {
  core::Point accel = (v_des - v) / dt;
  const double a = accel.norm();
  if (a > max_accel) accel *= max_accel / a;
  return mass * accel;
}

}  // namespace fieldcov::physics
