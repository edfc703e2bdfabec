// The deploy section of a robot file (docs/deploy.md): how the robot is reached when a learned
// controller runs on it. The robot config keeps the section as written; the deploy room reads it.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/robot_config.h"

namespace locomod::deploy {

/// A joystick as the paper's operator used it: one axis steers (the heading target lies up to
/// heading_range to the side), each button sends a runtime command ("toggle obstacle", "pause").
struct JoystickConfig {
  int heading_axis = 0;
  double heading_range = M_PI / 2;  // rad at full deflection
  double deadzone = 0.1;            // deflections below this leave the heading free
  std::vector<std::string> buttons;  // command per button index; "" = none
};

/// The bridge's topic names by role, the joystick's mapping and the messages the robot speaks.
/// Every part is optional.
struct DeployConfig {
  std::string path;  // the robot file, for error messages
  /// Topic per role: imu, odometry, range, joy, heading, command, status, joint_targets, joint_states.
  std::map<std::string, std::string> topics;
  std::optional<JoystickConfig> joystick;  // empty: axis 0, button k toggles the k-th module
  std::string output;    // the targets' message (message_kinds.h); empty = joint_state
  std::string attitude;  // "imu" or "odometry"; empty = imu
};

/// The topic roles a robot file's deploy.topics may name.
const std::vector<std::string>& deploy_topic_roles();

/// The robot file's deploy section (none: every default). Throws std::runtime_error naming the
/// file and the field ("robots/morf.json: field 'deploy.topics.lidar': unknown topic role ...").
DeployConfig read_deploy_config(const sim::RobotConfig& robot);

}  // namespace locomod::deploy
