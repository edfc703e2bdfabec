// The bridge's topic (or channel) name for each role: the defaults, then the robot file's
// deploy.topics, then the command line's --topic ROLE=NAME.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "server/deploy/deploy_config.h"

namespace locomod::deploy {

/// Role -> topic name. Relative names resolve in the bridge's namespace (ROS_NAMESPACE).
using TopicNames = std::map<std::string, std::string>;

/// Every role of deploy_topic_roles() named. Throws std::invalid_argument for an override
/// that is not ROLE=NAME or names an unknown role.
TopicNames topic_names(const DeployConfig& deploy, const std::vector<std::string>& overrides);

}  // namespace locomod::deploy
