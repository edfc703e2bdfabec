#include "core/attitude.h"

#include <algorithm>
#include <cmath>

namespace locomod {

Attitude attitude_of(const Eigen::Matrix3d& R) {
  Attitude a;
  a.roll = std::atan2(R(2, 1), R(2, 2));
  a.pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  a.yaw = std::atan2(R(1, 0), R(0, 0));
  return a;
}

double tilt_of(const Eigen::Matrix3d& R) { return std::acos(std::clamp(R(2, 2), -1.0, 1.0)); }

double wrap_angle(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

double YawUnwrapper::operator()(double yaw) {
  yaw_ = first_ ? yaw : yaw_ + wrap_angle(yaw - wrap_angle(yaw_));
  first_ = false;
  return yaw_;
}

}  // namespace locomod
