// Body attitude from an orientation: the roll, pitch and yaw the controller reads, computed the
// same way from a simulated body and from a real robot's IMU.
#pragma once

#include <Eigen/Geometry>

namespace locomod {

/// Roll about the body's long axis (+ = left side up), pitch about its lateral axis (+ = nose
/// down) and yaw (heading), rad, of a body-to-world rotation (z-y-x Euler angles).
struct Attitude {
  double roll = 0;
  double pitch = 0;
  double yaw = 0;  // (-pi, pi]
};
Attitude attitude_of(const Eigen::Matrix3d& body_to_world);

/// The angle between the body's z axis and the world's, rad.
double tilt_of(const Eigen::Matrix3d& body_to_world);

/// (-pi, pi].
double wrap_angle(double a);

/// Heading error the direction module reads: yaw minus the heading to the target, wrapped.
inline double heading_error(double yaw, double target_heading) { return wrap_angle(yaw - target_heading); }

/// Unwraps a yaw that jumps at +-pi into a continuous one. Feed it every control step.
class YawUnwrapper {
 public:
  double operator()(double yaw);

 private:
  bool first_ = true;
  double yaw_ = 0;
};

}  // namespace locomod
