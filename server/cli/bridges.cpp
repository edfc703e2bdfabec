#include "server/cli/bridges.h"

#include <stdexcept>

#include "server/deploy/deploy_config.h"
#include "server/deploy/message_kinds.h"
#include "server/deploy/topic_names.h"
#if LOCOMOD_WITH_ROS
#include "server/ros_bridge/ros_robot_link.h"
#include "server/ros_bridge/ros_sim_link.h"
#endif

namespace locomod::cli {
namespace {

void check_kind(const BridgeOptions& o) {
  if (o.kind != "ros") throw std::runtime_error("--bridge '" + o.kind + "': the bridges are: " + bridge_kinds());
#if !LOCOMOD_WITH_ROS
  throw std::runtime_error(
      "--bridge ros: this locomod was built without ROS. Install Debian's ROS 1 (apt-get install ros-core "
      "libroscpp-dev libsensor-msgs-dev libros-rosgraph-msgs-dev libstd-msgs-dev libnav-msgs-dev "
      "libtrajectory-msgs-dev; scripts/install-deps.sh does) and build again");
#endif
}

}  // namespace

void add_bridge_options(CLI::App* cmd, BridgeOptions& o, const std::string& other_side) {
  cmd->add_option("--bridge", o.kind, "How the " + other_side + " is reached: " + bridge_kinds() + " (default ros)");
  cmd->add_option("--topic", o.topics,
                  "Topic of a role, ROLE=NAME (roles: imu odometry range joy heading command status joint_targets "
                  "joint_states); over the robot file's deploy.topics; repeatable");
  cmd->add_option("--ros-master", o.ros_master, "ROS master URI (default: ROS_MASTER_URI)");
  cmd->add_option("--output", o.output,
                  "The joint targets' message: joint_state (sensor_msgs/JointState), float64_array "
                  "(std_msgs/Float64MultiArray, ros_control's position controllers) or trajectory "
                  "(trajectory_msgs/JointTrajectory); default the robot file's deploy.output, else joint_state");
  cmd->add_option("--attitude", o.attitude,
                  "Where the attitude comes from: imu (sensor_msgs/Imu) or odometry (nav_msgs/Odometry, a tracking "
                  "camera); default the robot file's deploy.attitude, else imu");
}

std::string bridge_kinds() {
#if LOCOMOD_WITH_ROS
  return "ros";
#else
  return "ros (not in this build: it was built without ROS)";
#endif
}

std::unique_ptr<deploy::RobotLink> open_robot_link(const BridgeOptions& o, const sim::RobotModel& robot) {
  check_kind(o);
#if LOCOMOD_WITH_ROS
  const deploy::DeployConfig d = deploy::read_deploy_config(robot.config);
  return std::make_unique<ros_bridge::RosRobotLink>(
      ros_bridge::RosSessionOptions{o.node_name, o.ros_master, 10, o.use_sim_time}, robot,
      deploy::topic_names(d, o.topics), deploy::message_kinds(d, o.output, o.attitude));
#else
  (void)robot;
  return nullptr;
#endif
}

std::unique_ptr<deploy::SimLink> open_sim_link(const BridgeOptions& o, const sim::RobotModel& robot) {
  check_kind(o);
#if LOCOMOD_WITH_ROS
  const deploy::DeployConfig d = deploy::read_deploy_config(robot.config);
  return std::make_unique<ros_bridge::RosSimLink>(ros_bridge::RosSessionOptions{o.node_name, o.ros_master, 10, false},
                                                  robot, deploy::topic_names(d, o.topics),
                                                  deploy::message_kinds(d, o.output, o.attitude));
#else
  (void)robot;
  return nullptr;
#endif
}

}  // namespace locomod::cli
