// The simulated robot's side of a bridge (`locomod sim-robot`): it speaks the topics a real
// robot does, and publishes the simulation's clock.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace locomod::deploy {

/// What a robot publishes in one control step.
struct RobotReadings {
  double time_s = 0;  // simulated time: the /clock the runtime may follow
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double range_m = 0;  // +inf when nothing is in range
  std::vector<double> joints;  // measured, URDF convention, controller order
  std::optional<double> heading;  // the operator's target heading (world yaw, rad), if any
  bool publish_imu = true;    // false while a fault silences it
  bool publish_range = true;
  bool publish_joints = true;
};

/// A connection from a simulated robot to whoever controls it. Thread-safe like RobotLink.
class SimLink {
 public:
  virtual ~SimLink() = default;
  virtual bool ok() = 0;
  /// Sensors, measured joints, the heading target and the clock of one step.
  virtual void publish(const RobotReadings& r) = 0;
  /// Publishes only the clock (while the simulation waits, so a runtime on sim time can run).
  virtual void publish_clock(double time_s) = 0;
  /// The newest joint targets received (URDF convention, controller order) and how many have
  /// arrived in all; empty before the first.
  virtual std::optional<std::vector<double>> latest_targets(uint64_t* count) = 0;
  /// The newest status document of the runtime, empty before the first; when it came
  /// (CLOCK_MONOTONIC, s) into received_s if given.
  virtual std::optional<std::string> latest_status(double* received_s = nullptr) = 0;
  /// A command to the runtime (the operator's: a module out, an activation switched).
  virtual void send_command(const std::string& command) = 0;
};

}  // namespace locomod::deploy
