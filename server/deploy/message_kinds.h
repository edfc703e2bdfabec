// Which messages a bridge speaks where robots differ: the joint targets' type (what the robot's
// position controllers take) and where the attitude comes from (an IMU, or a tracking camera's
// odometry).
#pragma once

#include <string>

#include "server/deploy/deploy_config.h"

namespace locomod::deploy {

/// The targets' message: sensor_msgs/JointState by name, std_msgs/Float64MultiArray in the robot
/// file's joint order (ros_control's JointGroupPositionController), or a one-point
/// trajectory_msgs/JointTrajectory (its joint_trajectory_controller).
enum class TargetMessage { JointState, Float64Array, Trajectory };
/// The attitude's message: sensor_msgs/Imu's orientation, or nav_msgs/Odometry's pose.
enum class AttitudeMessage { Imu, Odometry };

struct MessageKinds {
  TargetMessage targets = TargetMessage::JointState;
  AttitudeMessage attitude = AttitudeMessage::Imu;
};

/// The robot file's deploy.output and deploy.attitude, then the command line's (empty = the
/// file's). Throws std::invalid_argument naming the option and the values there are.
MessageKinds message_kinds(const DeployConfig& deploy, const std::string& output, const std::string& attitude);

/// "joint_state", "float64_array", "trajectory"; "imu", "odometry".
const char* output_name(TargetMessage m);
const char* attitude_name(AttitudeMessage m);

}  // namespace locomod::deploy
