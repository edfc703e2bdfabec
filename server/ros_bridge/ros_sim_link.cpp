#include "server/ros_bridge/ros_sim_link.h"

#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Float64.h>

#include <cmath>
#include <limits>

#include "server/deploy/monotonic_clock.h"

namespace locomod::ros_bridge {

RosSimLink::RosSimLink(const RosSessionOptions& session, const sim::RobotModel& robot,
                       const deploy::TopicNames& topics, deploy::MessageKinds kinds)
    : owned_session_(std::make_unique<RosSession>(session)),
      session_(*owned_session_),
      joints_(joint_names(robot)),
      kinds_(kinds),
      imu_frame_(robot.urdf.links[robot.imu_link].name),
      range_frame_(robot.urdf.links[robot.optic_link].name),
      range_max_(robot.optic_cutoff) {
  ros::NodeHandle& n = session_.node();
  using deploy::AttitudeMessage;
  using deploy::TargetMessage;
  using ros::message_traits::datatype;
  const bool odometry = kinds_.attitude == AttitudeMessage::Odometry;
  imu_ = odometry ? n.advertise<nav_msgs::Odometry>(topics.at("odometry"), 2) : n.advertise<sensor_msgs::Imu>(topics.at("imu"), 2);
  range_ = n.advertise<sensor_msgs::Range>(topics.at("range"), 2);
  joint_states_ = n.advertise<sensor_msgs::JointState>(topics.at("joint_states"), 2);
  heading_ = n.advertise<std_msgs::Float64>(topics.at("heading"), 2);
  command_ = n.advertise<std_msgs::String>(topics.at("command"), 50);
  clock_ = n.advertise<rosgraph_msgs::Clock>("/clock", 2);
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  const std::string& in = topics.at("joint_targets");
  std::string targets_type;
  switch (kinds_.targets) {
    case TargetMessage::JointState:
      subscribers_.push_back(n.subscribe(in, 2, &RosSimLink::on_joint_state, this, fast));
      targets_type = datatype<sensor_msgs::JointState>();
      break;
    case TargetMessage::Float64Array:
      subscribers_.push_back(n.subscribe(in, 2, &RosSimLink::on_array, this, fast));
      targets_type = datatype<std_msgs::Float64MultiArray>();
      break;
    case TargetMessage::Trajectory:
      subscribers_.push_back(n.subscribe(in, 2, &RosSimLink::on_trajectory, this, fast));
      targets_type = datatype<trajectory_msgs::JointTrajectory>();
      break;
  }
  subscribers_.push_back(n.subscribe(topics.at("status"), 10, &RosSimLink::on_status, this, fast));
  const char* attitude_type = odometry ? datatype<nav_msgs::Odometry>() : datatype<sensor_msgs::Imu>();
  for (const auto& [pub, type] : {std::pair{&imu_, attitude_type}, {&range_, datatype<sensor_msgs::Range>()},
                                  {&joint_states_, datatype<sensor_msgs::JointState>()},
                                  {&heading_, datatype<std_msgs::Float64>()}, {&command_, datatype<std_msgs::String>()},
                                  {&clock_, datatype<rosgraph_msgs::Clock>()}})
    session_.keep_registered(pub->getTopic(), type, true);
  session_.keep_registered(subscribers_[0].getTopic(), targets_type, false);
  session_.keep_registered(subscribers_[1].getTopic(), datatype<std_msgs::String>(), false);
}

void RosSimLink::publish_clock(double time_s) {
  rosgraph_msgs::Clock c;
  c.clock = ros::Time(time_s + kSimClockOrigin);
  clock_.publish(c);
}

void RosSimLink::publish(const deploy::RobotReadings& r) {
  const ros::Time stamp(r.time_s + kSimClockOrigin);
  if (r.publish_imu && kinds_.attitude == deploy::AttitudeMessage::Odometry) {
    // As a tracking camera reports it: the pose's orientation (its position is not simulated here).
    nav_msgs::Odometry odom;
    odom.header.stamp = stamp;
    odom.header.frame_id = "odom";
    odom.child_frame_id = imu_frame_;
    odom.pose.pose.orientation.w = r.orientation.w();
    odom.pose.pose.orientation.x = r.orientation.x();
    odom.pose.pose.orientation.y = r.orientation.y();
    odom.pose.pose.orientation.z = r.orientation.z();
    imu_.publish(odom);
  } else if (r.publish_imu) {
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

void RosSimLink::on_joint_state(const sensor_msgs::JointState::ConstPtr& m) { take(joints_.reorder(m->name, m->position)); }

// A JointGroupPositionController's command: the robot file's joint order, one position each.
void RosSimLink::on_array(const std_msgs::Float64MultiArray::ConstPtr& m) {
  if (m->data.size() == joints_.names().size()) take(m->data);
}

// A joint_trajectory_controller's goal: the runtime sends one point, the next control period's.
void RosSimLink::on_trajectory(const trajectory_msgs::JointTrajectory::ConstPtr& m) {
  if (!m->points.empty()) take(joints_.reorder(m->joint_names, m->points.back().positions));
}

void RosSimLink::take(std::optional<std::vector<double>> q) {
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
