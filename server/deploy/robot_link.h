// The runtime's side of a bridge to a robot (a real one, or `locomod sim-robot`): a clock,
// sensor readings and commands in, joint targets and status out.
#pragma once

#include <string>
#include <vector>

#include "server/deploy/sensor_snapshot.h"

namespace locomod::deploy {

/// A connection to one robot. Implementations are thread-safe: messages arrive on their own
/// threads, the runtime reads snapshots from its loop.
class RobotLink {
 public:
  virtual ~RobotLink() = default;
  /// The link's clock, s: monotonic time, or the simulator's /clock when it follows one.
  virtual double now_s() = 0;
  /// Sleeps until now_s() >= t_s; false when the link shut down meanwhile.
  virtual bool sleep_until(double t_s) = 0;
  /// False once the connection is gone (a ROS shutdown, Ctrl-C).
  virtual bool ok() = 0;
  /// The newest of every sensor into `into`, whose storage is reused (the loop must not allocate).
  virtual void read_sensors(SensorSnapshot& into) = 0;
  /// Commands received since the last call (runtime_command.h's language), oldest first.
  virtual std::vector<std::string> take_commands() = 0;
  /// Joint position targets: URDF convention, controller order (the robot file's joint names).
  virtual void send_targets(const std::vector<double>& q) = 0;
  /// The runtime's state as one JSON document (ControllerRuntime::status_json()).
  virtual void send_status(const std::string& json) = 0;
  /// Whether anyone takes the joint targets (a subscriber on the targets topic).
  virtual bool targets_taken() = 0;
  /// Where a role's messages come from or go to ("/morf/imu"), named in the runtime's messages;
  /// the role itself where a bridge has no names.
  virtual std::string topic(const std::string& role) const { return role; }
};

}  // namespace locomod::deploy
