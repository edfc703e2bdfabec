// What the controller and the plugins know of a robot's body: its legs with their tags and gait
// phases, the joints of a leg, and the sizes rewards measure against. Plain data, no physics.
#pragma once

#include <string>
#include <vector>

#include "core/plugin_api.h"

namespace locomod {

/// One leg: its name in the robot file and what a plugin may know of it.
struct LegLayout {
  std::string name;
  LocomodLeg tags{};
};

/// The body plan of one robot. Every leg has the same joints (the weights of a set are shared by
/// the legs), so a set holds kKernels weights per joint group.
struct RobotLayout {
  std::string robot;
  std::vector<std::string> joint_groups;  // a leg's joints in order, e.g. {"BC", "CF", "FT"}
  std::vector<LegLayout> legs;
  /// The neutral stance per joint group as a weight per kernel (the joint stands at about
  /// mean_kernel_sum() times it, controller convention): where a base's learning starts.
  std::vector<double> stance;
  double walk_height_m = 0;
  double width_m = 0;
  double height_m = 0;
  double leg_length_m = 0;

  int leg_count() const { return static_cast<int>(legs.size()); }
  int joints_per_leg() const { return static_cast<int>(joint_groups.size()); }
  int joint_count() const { return leg_count() * joints_per_leg(); }
  int weights_per_set() const;
  /// Throws std::invalid_argument when the layout cannot drive a controller (no legs, more than
  /// LOCOMOD_MAX_LEGS, no joints, a phase outside [0, 1), a side other than +-1).
  void check() const;
};

/// The plugin ABI's view of a layout (a copy of its tags and sizes), handed to every filter
/// and reward call. Not copyable: the view points into itself.
class RobotView {
 public:
  explicit RobotView(const RobotLayout& layout);
  RobotView(const RobotView&) = delete;
  RobotView& operator=(const RobotView&) = delete;
  const LocomodRobot* get() const { return &robot_; }
  /// The layout's robot name, for messages.
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::vector<LocomodLeg> legs_;
  LocomodRobot robot_{};
};

}  // namespace locomod
