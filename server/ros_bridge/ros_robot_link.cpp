#include "server/ros_bridge/ros_robot_link.h"

namespace locomod::ros_bridge {

RosRobotLink::RosRobotLink(const RosSessionOptions& session, const sim::RobotModel& robot,
                         const deploy::TopicNames& topics)
    : owned_session_(std::make_unique<RosSession>(session)),
      session_(*owned_session_), joints_(joint_names(robot)) {
  ros::NodeHandle& n = session_.node();
  // Small queues and no Nagle: a control loop wants the newest message now, not every message late.
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  subscribers_.push_back(n.subscribe(topics.at("imu"), 2, &RosRobotLink::on_imu, this, fast));
  subscribers_.push_back(n.subscribe(topics.at("range"), 2, &RosRobotLink::on_range, this, fast));
  subscribers_.push_back(n.subscribe(topics.at("joy"), 10, &RosRobotLink::on_joy, this, fast));
  subscribers_.push_back(n.subscribe(topics.at("heading"), 2, &RosRobotLink::on_heading, this, fast));
  subscribers_.push_back(n.subscribe(topics.at("command"), 50, &RosRobotLink::on_command, this, fast));
  subscribers_.push_back(n.subscribe(topics.at("joint_states"), 2, &RosRobotLink::on_joint_states, this, fast));
  targets_ = n.advertise<sensor_msgs::JointState>(topics.at("joint_targets"), 2);
  status_ = n.advertise<std_msgs::String>(topics.at("status"), 2, /*latch=*/true);
  targets_msg_.name = joints_.names();
}

deploy::SensorSnapshot RosRobotLink::sensors() {
  std::lock_guard<std::mutex> lock(mutex_);
  return snapshot_;
}

std::vector<std::string> RosRobotLink::take_commands() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out(commands_.begin(), commands_.end());
  commands_.clear();
  return out;
}

bool RosRobotLink::sleep_until(double t_s) {
  return session_.sleep_until(t_s, [this] {
    if (!targets_msg_.position.empty()) targets_.publish(targets_msg_);
  });
}

void RosRobotLink::send_targets(const std::vector<double>& q) {
  targets_msg_.header.stamp = session_.stamp();
  targets_msg_.position = q;
  targets_.publish(targets_msg_);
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

void RosRobotLink::on_imu(const sensor_msgs::Imu::ConstPtr& m) {
  deploy::ImuMessage imu;
  imu.orientation = Eigen::Quaterniond(m->orientation.w, m->orientation.x, m->orientation.y, m->orientation.z);
  const double now = received_at(m->header);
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
