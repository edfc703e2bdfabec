// A robot's joints as sensor_msgs/JointState names them: the robot file's URDF joint names, in
// controller order, and the index of each.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/robot_model.h"

namespace locomod::ros_bridge {

/// The URDF joint names of `robot`, controller order (leg by leg, joint groups in order).
std::vector<std::string> joint_names(const sim::RobotModel& robot);

/// Reorders a JointState's positions into controller order by name. Empty when a joint of the
/// robot is missing or a position is absent; extra joints are ignored.
class JointOrder {
 public:
  explicit JointOrder(std::vector<std::string> names);
  std::optional<std::vector<double>> reorder(const std::vector<std::string>& names,
                                             const std::vector<double>& positions) const;
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::map<std::string, size_t> index_;
};

}  // namespace locomod::ros_bridge
