// The simulated robot's SimLink over ROS 1: it publishes what a real robot's drivers would
// (sensor_msgs Imu, Range, JointState; the operator's heading) plus /clock, and takes
// joint targets in the message the runtime sends them in (message_kinds.h).
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <memory>
#include <mutex>

#include "server/deploy/message_kinds.h"
#include "server/deploy/sim_link.h"
#include "server/deploy/topic_names.h"
#include "server/ros_bridge/joint_names.h"
#include "server/ros_bridge/ros_session.h"

namespace locomod::ros_bridge {

/// `locomod sim-robot`'s side of the same topics RosRobotLink uses.
class RosSimLink : public deploy::SimLink {
 public:
  /// Connects to the master (RosSession throws when none answers).
  RosSimLink(const RosSessionOptions& session, const sim::RobotModel& robot, const deploy::TopicNames& topics,
             deploy::MessageKinds kinds);
  ~RosSimLink() override { session_.stop_callbacks(); }

  bool ok() override { return session_.ok(); }
  void publish(const deploy::RobotReadings& r) override;
  void publish_clock(double time_s) override;
  std::optional<std::vector<double>> latest_targets(uint64_t* count) override;
  std::optional<std::string> latest_status(double* received_s = nullptr) override;
  void send_command(const std::string& command) override;

 private:
  void on_joint_state(const sensor_msgs::JointState::ConstPtr& m);
  void on_array(const std_msgs::Float64MultiArray::ConstPtr& m);
  void on_trajectory(const trajectory_msgs::JointTrajectory::ConstPtr& m);
  void take(std::optional<std::vector<double>> q);
  void on_status(const std_msgs::String::ConstPtr& m);

  std::unique_ptr<RosSession> owned_session_;
  RosSession& session_;
  JointOrder joints_;
  deploy::MessageKinds kinds_;
  std::string imu_frame_, range_frame_;
  double range_max_;
  ros::Publisher imu_, range_, joint_states_, heading_, command_, clock_;
  std::vector<ros::Subscriber> subscribers_;
  std::mutex mutex_;
  std::optional<std::vector<double>> targets_;
  uint64_t target_count_ = 0;
  std::optional<std::string> status_;
  double status_received_s_ = 0;
};

}  // namespace locomod::ros_bridge
