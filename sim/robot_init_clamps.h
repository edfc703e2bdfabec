// `robot init`'s clamp rule (docs/robots.md, section 0): each joint's range derived from the
// robot's kinematics around its neutral stance, so that a drafted file cannot let the learner
// fold the legs under the body or set the body on the ground, whatever the URDF's limits are.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/robot_model.h"

namespace locomod::sim {

/// Each joint's clamp by the kinematic rule, with a note per joint group on what bounded it.
struct KinematicClamps {
  std::vector<std::array<double, 2>> clamp;  // controller order, URDF convention, rad
  std::vector<std::string> notes;
};

/// The rule, on `robot` standing in its neutral stance. A joint group that tilts the leg moves on
/// every leg at once (the legs share the weights): its range ends where the body would come within
/// kMinBellyClearanceOfLeg of the leg length of the ground, or, in a direction that first raises the
/// body, where it stands highest (further, the foot only folds in under the leg). A hip yaw leaves
/// the height alone: its foot may move fore and aft half-way to the next foot on its side. Always
/// inside the URDF's limits.
KinematicClamps kinematic_clamps(const RobotModel& robot);

}  // namespace locomod::sim
