// Where `locomod run`'s commands come from in one control step: the terminal (another thread),
// the link's command topic and the joystick's buttons; the joystick's axis and the heading topic
// go to the heading arbiter.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "server/deploy/heading_arbiter.h"
#include "server/deploy/joystick_map.h"
#include "server/deploy/robot_link.h"
#include "server/deploy/sensor_snapshot.h"

namespace locomod::deploy {

/// Gathers each step's commands into storage it keeps (the loop must not allocate).
class CommandIntake {
 public:
  explicit CommandIntake(JoystickMap joystick) : joystick_(std::move(joystick)) {}
  /// Queues a command from another thread; it is gathered at the next step.
  void post(const std::string& command);
  /// This step's commands, oldest source first: the terminal's (unless its thread holds them
  /// just now: then at the next step), the link's, the joystick buttons pressed. New joystick
  /// and heading messages of `s` are told to `heading`.
  const std::vector<std::string>& gather(RobotLink& link, const SensorSnapshot& s, HeadingArbiter& heading);

 private:
  JoystickMap joystick_;
  std::mutex posted_mutex_;
  std::vector<std::string> posted_, commands_;  // swapped each step: their storage is kept
  uint64_t heading_count_ = 0, joy_count_ = 0;
};

}  // namespace locomod::deploy
