// The runtime's RobotLink over ROS 1: sensor_msgs Imu, Range and Joy, a heading and a command
// topic in; sensor_msgs/JointState targets (the robot's joint names) and a status topic out.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Joy.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>

#include <deque>
#include <memory>
#include <mutex>

#include "server/deploy/robot_link.h"
#include "server/deploy/topic_names.h"
#include "server/ros_bridge/joint_names.h"
#include "server/ros_bridge/ros_session.h"

namespace locomod::ros_bridge {

/// A robot reached over ROS: every topic of `topics` (deploy::topic_names) subscribed or
/// advertised on `session`'s node.
class RosRobotLink : public deploy::RobotLink {
 public:
  /// Connects to the master (RosSession throws when none answers).
  RosRobotLink(const RosSessionOptions& session, const sim::RobotModel& robot, const deploy::TopicNames& topics);
  ~RosRobotLink() override { session_.stop_callbacks(); }

  double now_s() override { return session_.now_s(); }
  /// On sim time it sends the last targets again while it waits: a simulator that waits for
  /// them before its clock moves (the first ones may go before it subscribed) gets them.
  bool sleep_until(double t_s) override;
  bool ok() override { return session_.ok(); }
  deploy::SensorSnapshot sensors() override;
  std::vector<std::string> take_commands() override;
  void send_targets(const std::vector<double>& q) override;
  void send_status(const std::string& json) override;

 private:
  /// When a message counts as received: its stamp on sim time, else now (stamps from another
  /// machine's clock say nothing about this one's).
  double received_at(const std_msgs::Header& h) const;
  void on_imu(const sensor_msgs::Imu::ConstPtr& m);
  void on_range(const sensor_msgs::Range::ConstPtr& m);
  void on_joy(const sensor_msgs::Joy::ConstPtr& m);
  void on_heading(const std_msgs::Float64::ConstPtr& m);
  void on_command(const std_msgs::String::ConstPtr& m);
  void on_joint_states(const sensor_msgs::JointState::ConstPtr& m);

  std::unique_ptr<RosSession> owned_session_;
  RosSession& session_;
  JointOrder joints_;
  std::mutex mutex_;
  deploy::SensorSnapshot snapshot_;
  std::deque<std::string> commands_;
  std::vector<ros::Subscriber> subscribers_;
  ros::Publisher targets_, status_;
  sensor_msgs::JointState targets_msg_;
};

}  // namespace locomod::ros_bridge
