#include "sim/servo.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>

#include "sim/world.h"

namespace locomod::sim {

JointServos::JointServos(World& world, double gain_scale, int latency_steps)
    : world_(world),
      gain_scale_(gain_scale),
      latency_steps_(latency_steps),
      targets_(world.robot().joint_count()),
      setpoints_(world.robot().joint_count()),
      velocities_(world.robot().joint_count()) {
  sync();
}

void JointServos::command(const std::vector<double>& targets) {
  if (latency_steps_ == 0) {
    targets_ = targets;
    return;
  }
  delayed_.push_back(targets);
  targets_ = std::move(delayed_.front());
  delayed_.pop_front();
}

void JointServos::sync() {
  for (size_t j = 0; j < targets_.size(); ++j) {
    setpoints_[j] = targets_[j] = world_.joint_position(int(j));
    velocities_[j] = world_.joint_velocity(int(j));
  }
  delayed_.assign(latency_steps_, targets_);
}

void JointServos::apply() {
  const ServoConfig& s = world_.robot().config.servo;
  btMultiBody& body = world_.multibody();
  const double max_move = s.max_speed * world_.dt();
  // Without a filter the weight is exactly 1, and the damping sees the raw velocity bit for bit.
  const double new_weight = world_.dt() / (s.velocity_filter + world_.dt());
  for (int j = 0; j < static_cast<int>(targets_.size()); ++j) {
    setpoints_[j] += std::clamp(targets_[j] - setpoints_[j], -max_move, max_move);
    velocities_[j] = new_weight * world_.joint_velocity(j) + (1 - new_weight) * velocities_[j];
    const double torque = gain_scale_ * (s.kp * (setpoints_[j] - world_.joint_position(j)) - s.kd * velocities_[j]);
    body.addJointTorque(world_.robot().joint_link[j] - 1, std::clamp(torque, -s.max_torque, s.max_torque));
  }
}

}  // namespace locomod::sim
