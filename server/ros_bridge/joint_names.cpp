#include "server/ros_bridge/joint_names.h"

namespace locomod::ros_bridge {

std::vector<std::string> joint_names(const sim::RobotModel& robot) {
  std::vector<std::string> names;
  for (const sim::LegConfig& leg : robot.config.legs)
    for (const sim::JointConfig& j : leg.joints) names.push_back(j.urdf);
  return names;
}

JointOrder::JointOrder(std::vector<std::string> names) : names_(std::move(names)) {
  for (size_t i = 0; i < names_.size(); ++i) index_[names_[i]] = i;
}

std::optional<std::vector<double>> JointOrder::reorder(const std::vector<std::string>& names,
                                                       const std::vector<double>& positions) const {
  if (positions.size() < names.size()) return std::nullopt;
  std::vector<double> q(names_.size());
  std::vector<char> seen(names_.size(), 0);
  size_t found = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    const auto it = index_.find(names[i]);
    if (it == index_.end() || seen[it->second]) continue;
    q[it->second] = positions[i];
    seen[it->second] = 1;
    ++found;
  }
  if (found != names_.size()) return std::nullopt;
  return q;
}

}  // namespace locomod::ros_bridge
