// What `locomod robot check` reports of a robot: its legs, joints, tags and phases, the sizes
// measured from its stance, the foot shapes chosen, and whether it stands in that stance.
#pragma once

#include <string>

#include "sim/robot_model.h"
#include "sim/rollout.h"

namespace locomod::sim {

/// A robot standing for a while in its neutral stance (the base's starting point), on flat ground.
struct StandTest {
  double seconds = 2;
  RolloutResult result;
  /// Upright, not failed, and the body held up at least half its standing height.
  bool stands = false;
};

/// Runs the stand test: every kernel of a joint group at the stance weight, no rhythm.
StandTest stand_test(const RobotModel& robot, double seconds = 2);

/// A human-readable description of the robot and of its stand test, several lines.
std::string describe_robot(const RobotModel& robot, const StandTest& stand);

}  // namespace locomod::sim
