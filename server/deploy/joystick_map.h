// A joystick as the paper's operator used it: one axis steers the heading target, buttons send
// runtime commands (module toggles, pause), each once per press.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "server/deploy/sensor_snapshot.h"
#include "server/deploy/deploy_config.h"

namespace locomod::deploy {

/// Turns joystick messages into a steering angle and commands.
class JoystickMap {
 public:
  /// Throws std::invalid_argument naming the button whose command does not parse.
  explicit JoystickMap(JoystickConfig config);
  /// The robot file's mapping, or by default: axis 0 steers, button k toggles modules[k].
  static JoystickConfig default_config(const std::vector<std::string>& modules);

  /// Commands of the buttons pressed since the previous message (each press once).
  std::vector<std::string> pressed(const JoyMessage& m);
  /// Where the heading target lies, rad to the left of the robot's heading; empty while the
  /// steering axis is within its dead zone.
  std::optional<double> steering(const JoyMessage& m) const;

 private:
  JoystickConfig config_;
  std::vector<int32_t> last_buttons_;
};

}  // namespace locomod::deploy
