// What a robot's bridge last received of each sensor, and when: the runtime's view of the robot.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace locomod::deploy {

/// The newest message of one source and when it arrived (the link's clock, s). count is how
/// many have arrived: 0 = never, and a changed count is a new message.
template <class T>
struct Latest {
  T value{};
  double received_s = 0;
  uint64_t count = 0;
};

/// An IMU message: the body's orientation in the world (a real IMU's world is its start or
/// magnetic north; headings are in the same frame).
struct ImuMessage {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// A joystick message (sensor_msgs/Joy): axes in [-1, 1], buttons 0 or 1.
struct JoyMessage {
  std::vector<float> axes;
  std::vector<int32_t> buttons;
};

/// Everything the runtime reads of the robot in one control step.
struct SensorSnapshot {
  Latest<ImuMessage> imu;
  /// Range sensor, m: +inf when nothing is in range, NaN when the reading is invalid (REP 117).
  Latest<double> range;
  Latest<JoyMessage> joy;
  /// Target heading, world-frame yaw (rad), from a topic; NaN clears it.
  Latest<double> heading;
  /// Measured joint positions, URDF convention, controller order.
  Latest<std::vector<double>> joints;
};

}  // namespace locomod::deploy
