#include "server/deploy/topic_names.h"

#include <algorithm>
#include <stdexcept>

namespace locomod::deploy {

TopicNames topic_names(const DeployConfig& deploy, const std::vector<std::string>& overrides) {
  TopicNames names = {{"imu", "imu"},
                      {"odometry", "odom"},
                      {"range", "range"},
                      {"joy", "joy"},
                      {"heading", "locomod/heading"},
                      {"command", "locomod/command"},
                      {"status", "locomod/status"},
                      {"joint_targets", "joint_targets"},
                      {"joint_states", "joint_states"}};
  for (const auto& [role, topic] : deploy.topics) names[role] = topic;
  const std::vector<std::string>& roles = deploy_topic_roles();
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    const std::string role = o.substr(0, eq);
    if (eq == std::string::npos || eq + 1 == o.size())
      throw std::invalid_argument("--topic '" + o + "': expected ROLE=NAME, e.g. imu=/morf/imu");
    if (std::find(roles.begin(), roles.end(), role) == roles.end()) {
      std::string known;
      for (const std::string& r : roles) known += (known.empty() ? "" : ", ") + r;
      throw std::invalid_argument("--topic '" + o + "': unknown role '" + role + "' (roles: " + known + ")");
    }
    names[role] = o.substr(eq + 1);
  }
  return names;
}

}  // namespace locomod::deploy
