// Position servos on the robot's joints, modelled on a Dynamixel XM430 in position mode with a
// velocity profile: the set-point moves toward the target at most at the servo's speed, and a
// PD torque, limited to the stall torque, tracks the set-point. The damping acts on the joint
// velocity, optionally low-passed as a servo's own velocity estimate is.
#pragma once

#include <deque>
#include <vector>

#include "core/types.h"

namespace locomod::sim {

class World;

/// The joint servos of one world. A torque servo, not a Bullet motor constraint: each
/// motor row costs a full articulated-body pass per physics step, and at this robot's size
/// they made the solver several times slower (docs/simulation.md, "Speed").
class JointServos {
 public:
  /// Starts with targets at the current joint positions. gain_scale multiplies kp and kd;
  /// latency_steps delays every command by that many calls (a slower bus or servo firmware),
  /// the servos holding their start targets meanwhile.
  explicit JointServos(World& world, double gain_scale = 1, int latency_steps = 0);

  /// New position targets (sim convention, rad, already clamped), held until the next call
  /// (or applied latency_steps calls later).
  void command(const std::vector<double>& targets);
  const std::vector<double>& targets() const { return targets_; }
  /// Puts the set-points at the current joint positions (after World::reset_pose).
  void sync();
  /// Applies this physics step's torques; call before every World::step() (Bullet clears
  /// applied torques after each step).
  void apply();

 private:
  World& world_;
  double gain_scale_;
  int latency_steps_;
  std::vector<double> targets_;
  std::vector<double> setpoints_;
  std::vector<double> velocities_;  // what the damping sees: the joint velocity, low-passed
  std::deque<std::vector<double>> delayed_;  // commands not yet applied, oldest first
};

}  // namespace locomod::sim
