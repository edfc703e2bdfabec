// The bridges `locomod run` and `locomod sim-robot` can speak, opened by kind ("ros"). A kind
// this build lacks is an error that says how to get it.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "server/deploy/robot_link.h"
#include "server/deploy/sim_link.h"
#include "sim/robot_model.h"

namespace locomod::cli {

/// What a bridge is opened with: its kind, topic overrides (ROLE=NAME) and ROS's settings.
struct BridgeOptions {
  std::string kind = "ros";
  std::vector<std::string> topics;
  std::string ros_master;  // empty: ROS_MASTER_URI
  bool use_sim_time = false;
  std::string node_name;
  std::string output, attitude;  // empty: the robot file's deploy.output and deploy.attitude
};

/// --bridge, --topic, --ros-master, --output and --attitude, the same on both commands;
/// `other_side` is who is reached.
void add_bridge_options(CLI::App* cmd, BridgeOptions& o, const std::string& other_side);

/// The bridge kinds of this build, for --help ("ros", or none).
std::string bridge_kinds();
std::unique_ptr<deploy::RobotLink> open_robot_link(const BridgeOptions& o, const sim::RobotModel& robot);
std::unique_ptr<deploy::SimLink> open_sim_link(const BridgeOptions& o, const sim::RobotModel& robot);

}  // namespace locomod::cli
