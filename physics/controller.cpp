#include "physics/controller.h"

#include <algorithm>
#include <cmath>

namespace fieldcov::physics {

core::Point approach_velocity(const core::Point& to_target, const ApproachLaw& law) {
  const double d = to_target.norm();
  if (d == 0.0) return core::Point::Zero();
  const double speed = std::min(
      {law.max_speed, std::sqrt(2.0 * law.brake_fraction * law.max_accel * d), law.gain * d});
  return to_target * (speed / d);
}

core::Point actuator_force(double mass, const core::Point& v, const core::Point& v_des, double dt,
                           double max_accel) {
  core::Point accel = (v_des - v) / dt;
  const double a = accel.norm();
  if (a > max_accel) accel *= max_accel / a;
  return mass * accel;
}

}  // namespace fieldcov::physics
