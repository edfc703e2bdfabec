#include "server/ros_bridge/ros_sim_link.h"

#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Float64.h>

#include <cmath>
#include <limits>

#include "server/deploy/monotonic_clock.h"

namespace locomod::ros_bridge {

RosSimLink::RosSimLink(const RosSessionOptions& session, const sim::RobotModel& robot,
                         const deploy::TopicNames& topics)
    : owned_session_(std::make_unique<RosSession>(session)),
      session_(*owned_session_),
      joints_(joint_names(robot)),
      imu_frame_(robot.urdf.links[robot.imu_link].name),
      range_frame_(robot.urdf.links[robot.optic_link].name),
      range_max_(robot.optic_cutoff) {
  ros::NodeHandle& n = session_.node();
  imu_ = n.advertise<sensor_msgs::Imu>(topics.at("imu"), 2);
  range_ = n.advertise<sensor_msgs::Range>(topics.at("range"), 2);
  joint_states_ = n.advertise<sensor_msgs::JointState>(topics.at("joint_states"), 2);
  heading_ = n.advertise<std_msgs::Float64>(topics.at("heading"), 2);
  command_ = n.advertise<std_msgs::String>(topics.at("command"), 50);
  clock_ = n.advertise<rosgraph_msgs::Clock>("/clock", 2);
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  subscribers_.push_back(n.subscribe(topics.at("joint_targets"), 2, &RosSimLink::on_targets, this, fast));
  subscribers_.push_back(n.subscribe(topics.at("status"), 10, &RosSimLink::on_status, this, fast));
}

void RosSimLink::publish_clock(double time_s) {
  rosgraph_msgs::Clock c;
  c.clock = ros::Time(time_s + kSimClockOrigin);
  clock_.publish(c);
}

void RosSimLink::publish(const deploy::RobotReadings& r) {
  const ros::Time stamp(r.time_s + kSimClockOrigin);
  if (r.publish_imu) {
    sensor_msgs::Imu imu;
    imu.header.stamp = stamp;
    imu.header.frame_id = imu_frame_;
    imu.orientation.w = r.orientation.w();
    imu.orientation.x = r.orientation.x();
    imu.orientation.y = r.orientation.y();
    imu.orientation.z = r.orientation.z();
    imu.angular_velocity_covariance[0] = -1;  // REP 145: not measured
    imu.linear_acceleration_covariance[0] = -1;
    imu_.publish(imu);
  }
  if (r.publish_range) {
    sensor_msgs::Range range;
    range.header.stamp = stamp;
    range.header.frame_id = range_frame_;
    range.radiation_type = sensor_msgs::Range::INFRARED;
    range.min_range = 0;
    range.max_range = float(range_max_);
    range.range = std::isfinite(r.range_m) ? float(r.range_m) : std::numeric_limits<float>::infinity();
    range_.publish(range);
  }
  if (r.publish_joints) {
    sensor_msgs::JointState joints;
    joints.header.stamp = stamp;
    joints.name = joints_.names();
    joints.position = r.joints;
    joint_states_.publish(joints);
  }
  std_msgs::Float64 heading;
  heading.data = r.heading ? *r.heading : std::numeric_limits<double>::quiet_NaN();
  heading_.publish(heading);
  publish_clock(r.time_s);
}

std::optional<std::vector<double>> RosSimLink::latest_targets(uint64_t* count) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (count) *count = target_count_;
  return targets_;
}

std::optional<std::string> RosSimLink::latest_status(double* received_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (received_s) *received_s = status_received_s_;
  return status_;
}

void RosSimLink::send_command(const std::string& command) {
  std_msgs::String m;
  m.data = command;
  command_.publish(m);
}

void RosSimLink::on_targets(const sensor_msgs::JointState::ConstPtr& m) {
  std::optional<std::vector<double>> q = joints_.reorder(m->name, m->position);
  if (!q) return;
  std::lock_guard<std::mutex> lock(mutex_);
  targets_ = std::move(q);
  ++target_count_;
}

void RosSimLink::on_status(const std_msgs::String::ConstPtr& m) {
  const double now = deploy::monotonic_now_s();
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = m->data;
  status_received_s_ = now;
}

}  // namespace locomod::ros_bridge
