#include "server/ros_bridge/ros_robot_link.h"

namespace locomod::ros_bridge {

RosRobotLink::RosRobotLink(const RosSessionOptions& session, const sim::RobotModel& robot,
                           const deploy::TopicNames& topics, deploy::MessageKinds kinds)
    : owned_session_(std::make_unique<RosSession>(session)),
      session_(*owned_session_),
      joints_(joint_names(robot)),
      kinds_(kinds),
      period_s_(1.0 / robot.config.physics.controller_rate_hz) {
  ros::NodeHandle& n = session_.node();
  for (const auto& [role, name] : topics) resolved_[role] = n.resolveName(name);
  using deploy::AttitudeMessage;
  using deploy::TargetMessage;
  if (kinds_.attitude == AttitudeMessage::Odometry) {
    resolved_["imu"] = resolved_.at("odometry");  // the attitude's messages say where they come from
    subscribe<nav_msgs::Odometry>("odometry", 2, &RosRobotLink::on_odometry);
  } else {
    subscribe<sensor_msgs::Imu>("imu", 2, &RosRobotLink::on_imu);
  }
  subscribe<sensor_msgs::Range>("range", 2, &RosRobotLink::on_range);
  subscribe<sensor_msgs::Joy>("joy", 10, &RosRobotLink::on_joy);
  subscribe<std_msgs::Float64>("heading", 2, &RosRobotLink::on_heading);
  subscribe<std_msgs::String>("command", 50, &RosRobotLink::on_command);
  subscribe<sensor_msgs::JointState>("joint_states", 2, &RosRobotLink::on_joint_states);
  const std::string& out = resolved_.at("joint_targets");
  switch (kinds_.targets) {
    case TargetMessage::JointState:
      targets_ = n.advertise<sensor_msgs::JointState>(out, 2);
      session_.keep_registered(out, ros::message_traits::datatype<sensor_msgs::JointState>(), true);
      break;
    case TargetMessage::Float64Array:
      targets_ = n.advertise<std_msgs::Float64MultiArray>(out, 2);
      session_.keep_registered(out, ros::message_traits::datatype<std_msgs::Float64MultiArray>(), true);
      break;
    case TargetMessage::Trajectory:
      targets_ = n.advertise<trajectory_msgs::JointTrajectory>(out, 2);
      session_.keep_registered(out, ros::message_traits::datatype<trajectory_msgs::JointTrajectory>(), true);
      break;
  }
  status_ = n.advertise<std_msgs::String>(resolved_.at("status"), 2, /*latch=*/true);
  session_.keep_registered(status_.getTopic(), ros::message_traits::datatype<std_msgs::String>(), true);
  const size_t n_joints = joints_.names().size();
  joint_state_msg_.name = joints_.names();
  joint_state_msg_.position.resize(n_joints);
  // One dimension labelled "joints": the position controller's own joint list must be this order.
  array_msg_.layout.dim.resize(1);
  array_msg_.layout.dim[0].label = "joints";
  array_msg_.layout.dim[0].size = uint32_t(n_joints);
  array_msg_.layout.dim[0].stride = uint32_t(n_joints);
  array_msg_.data.resize(n_joints);
  trajectory_msg_.joint_names = joints_.names();
  trajectory_msg_.points.resize(1);
  trajectory_msg_.points[0].positions.resize(n_joints);
  trajectory_msg_.points[0].time_from_start = ros::Duration(period_s_);
}

template <class M>
void RosRobotLink::subscribe(const std::string& role, uint32_t queue,
                             void (RosRobotLink::*on)(const typename M::ConstPtr&)) {
  // Small queues and no Nagle: a control loop wants the newest message now, not every message late.
  subscribers_.push_back(session_.node().subscribe(resolved_.at(role), queue, on, this, ros::TransportHints().tcpNoDelay()));
  session_.keep_registered(subscribers_.back().getTopic(), ros::message_traits::datatype<M>(), false);
}

void RosRobotLink::read_sensors(deploy::SensorSnapshot& into) {
  // A callback holds the lock for a copy: on the other core that is over within a few tries; on
  // this one it waits for the loop, which must not wait for it.
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) continue;
    into = snapshot_;  // vectors of the same size: copied into the storage they have
    return;
  }
}

std::vector<std::string> RosRobotLink::take_commands() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out(commands_.begin(), commands_.end());
  commands_.clear();
  return out;
}

bool RosRobotLink::sleep_until(double t_s) {
  return session_.sleep_until(t_s, [this] {
    if (sent_any_) publish_targets();
  });
}

void RosRobotLink::send_targets(const std::vector<double>& q) {
  // Copied into messages sized once: no allocation here beyond roscpp's own.
  std::copy(q.begin(), q.end(), joint_state_msg_.position.begin());
  std::copy(q.begin(), q.end(), array_msg_.data.begin());
  std::copy(q.begin(), q.end(), trajectory_msg_.points[0].positions.begin());
  sent_any_ = true;
  publish_targets();
}

void RosRobotLink::publish_targets() {
  const ros::Time stamp = session_.stamp();
  switch (kinds_.targets) {
    case deploy::TargetMessage::JointState:
      joint_state_msg_.header.stamp = stamp;
      targets_.publish(joint_state_msg_);
      break;
    case deploy::TargetMessage::Float64Array: targets_.publish(array_msg_); break;
    case deploy::TargetMessage::Trajectory:
      // Stamped now: the point is due one control period from now (a stamp of 0 would mean "on arrival").
      trajectory_msg_.header.stamp = stamp;
      targets_.publish(trajectory_msg_);
      break;
  }
}

void RosRobotLink::send_status(const std::string& json) {
  std_msgs::String m;
  m.data = json;
  status_.publish(m);
}

double RosRobotLink::received_at(const std_msgs::Header& h) const {
  // On sim time a message's age is the simulation's: a late simulator is late with its clock too,
  // and a tick that overtakes a message on another connection does not make the message old.
  return session_.sim_time() && !h.stamp.isZero() ? h.stamp.toSec() - kSimClockOrigin : session_.now_s();
}

template <class T>
void store(deploy::Latest<T>& slot, T value, double now) {
  slot.value = std::move(value);
  slot.received_s = now;
  ++slot.count;
}

void RosRobotLink::on_imu(const sensor_msgs::Imu::ConstPtr& m) { on_attitude(m->orientation, m->header); }

// A tracking camera's odometry (the T265's): its pose's orientation is the body's attitude.
void RosRobotLink::on_odometry(const nav_msgs::Odometry::ConstPtr& m) { on_attitude(m->pose.pose.orientation, m->header); }

void RosRobotLink::on_attitude(const geometry_msgs::Quaternion& q, const std_msgs::Header& h) {
  deploy::ImuMessage imu;
  imu.orientation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
  const double now = received_at(h);
  std::lock_guard<std::mutex> lock(mutex_);
  store(snapshot_.imu, imu, now);
}

void RosRobotLink::on_range(const sensor_msgs::Range::ConstPtr& m) {
  const double now = received_at(m->header);
  std::lock_guard<std::mutex> lock(mutex_);
  store(snapshot_.range, double(m->range), now);
}

void RosRobotLink::on_joy(const sensor_msgs::Joy::ConstPtr& m) {
  deploy::JoyMessage joy{m->axes, m->buttons};
  const double now = session_.now_s();
  std::lock_guard<std::mutex> lock(mutex_);
  store(snapshot_.joy, std::move(joy), now);
}

void RosRobotLink::on_heading(const std_msgs::Float64::ConstPtr& m) {
  const double now = session_.now_s();
  std::lock_guard<std::mutex> lock(mutex_);
  store(snapshot_.heading, m->data, now);
}

void RosRobotLink::on_command(const std_msgs::String::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  commands_.push_back(m->data);
}

void RosRobotLink::on_joint_states(const sensor_msgs::JointState::ConstPtr& m) {
  std::optional<std::vector<double>> q = joints_.reorder(m->name, m->position);
  if (!q) return;  // not this robot's joints (or a partial message): nothing to start from
  const double now = session_.now_s();
  std::lock_guard<std::mutex> lock(mutex_);
  store(snapshot_.joints, std::move(*q), now);
}

}  // namespace locomod::ros_bridge
