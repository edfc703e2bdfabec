// The runtime's RobotLink over ROS 1: sensor_msgs Imu (or nav_msgs/Odometry), Range, Joy and
// JointState, a heading and a command topic in; joint targets (sensor_msgs/JointState,
// std_msgs/Float64MultiArray or trajectory_msgs/JointTrajectory) and a status topic out.
#pragma once

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Joy.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <deque>
#include <memory>
#include <mutex>

#include "server/deploy/message_kinds.h"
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
  RosRobotLink(const RosSessionOptions& session, const sim::RobotModel& robot, const deploy::TopicNames& topics,
               deploy::MessageKinds kinds);
  ~RosRobotLink() override { session_.stop_callbacks(); }

  double now_s() override { return session_.now_s(); }
  /// On sim time it sends the last targets again while it waits: a simulator that waits for
  /// them before its clock moves (the first ones may go before it subscribed) gets them.
  bool sleep_until(double t_s) override;
  bool ok() override { return session_.ok(); }
  /// Never waits for a callback: when one holds the snapshot for longer than a few tries, the
  /// loop keeps what it read last (a period old at most).
  void read_sensors(deploy::SensorSnapshot& into) override;
  std::vector<std::string> take_commands() override;
  void send_targets(const std::vector<double>& q) override;
  void send_status(const std::string& json) override;
  bool targets_taken() override { return targets_.getNumSubscribers() > 0; }
  std::string topic(const std::string& role) const override { return resolved_.at(role); }

 private:
  /// When a message counts as received: its stamp on sim time, else now (stamps from another
  /// machine's clock say nothing about this one's).
  double received_at(const std_msgs::Header& h) const;
  void on_imu(const sensor_msgs::Imu::ConstPtr& m);
  void on_odometry(const nav_msgs::Odometry::ConstPtr& m);
  void on_attitude(const geometry_msgs::Quaternion& q, const std_msgs::Header& h);
  /// The last targets again, in the message kinds_ says.
  void publish_targets();
  void on_range(const sensor_msgs::Range::ConstPtr& m);
  void on_joy(const sensor_msgs::Joy::ConstPtr& m);
  void on_heading(const std_msgs::Float64::ConstPtr& m);
  void on_command(const std_msgs::String::ConstPtr& m);
  void on_joint_states(const sensor_msgs::JointState::ConstPtr& m);

  template <class M>
  void subscribe(const std::string& role, uint32_t queue, void (RosRobotLink::*on)(const typename M::ConstPtr&));

  std::unique_ptr<RosSession> owned_session_;
  RosSession& session_;
  JointOrder joints_;
  std::map<std::string, std::string> resolved_;  // role -> resolved topic name
  std::mutex mutex_;
  deploy::SensorSnapshot snapshot_;
  std::deque<std::string> commands_;
  std::vector<ros::Subscriber> subscribers_;
  deploy::MessageKinds kinds_;
  double period_s_;  // a trajectory point is due one control period after it is sent
  ros::Publisher targets_, status_;
  bool sent_any_ = false;
  sensor_msgs::JointState joint_state_msg_;
  std_msgs::Float64MultiArray array_msg_;
  trajectory_msgs::JointTrajectory trajectory_msg_;
};

}  // namespace locomod::ros_bridge
