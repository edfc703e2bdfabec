// The controller's sensor frame on a robot: built from the newest messages as the simulator's
// sensors build it in a rollout (the same core/attitude code).
#pragma once

#include <optional>

#include "core/attitude.h"
#include "core/types.h"
#include "server/deploy/heading_arbiter.h"
#include "server/deploy/sensor_snapshot.h"
#include "sim/robot_model.h"

namespace locomod::deploy {

/// Roll, pitch and the unwrapped yaw from the IMU's orientation, the heading error to the
/// arbiter's target, and the optic hit from the range and the robot's cut-off.
class FrameBuilder {
 public:
  explicit FrameBuilder(const sim::RobotModel& robot) : robot_(robot) {}
  /// The frame of controller time `t_s`; a range that is not fresh counts as seeing nothing.
  SensorFrame frame(const SensorSnapshot& s, double t_s, const HeadingArbiter& heading, bool range_fresh);
  /// The last frame's yaw (wrapped, rad): where `turn` turns from.
  double last_yaw() const { return last_yaw_; }
  /// The last frame's heading error, rad; empty without a target.
  const std::optional<double>& heading_error() const { return heading_error_; }

 private:
  const sim::RobotModel& robot_;
  YawUnwrapper unwrap_;
  double last_yaw_ = 0;
  std::optional<double> heading_error_;
};

}  // namespace locomod::deploy
