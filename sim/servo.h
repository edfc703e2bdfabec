// Position servos on the robot's joints, modelled on a Dynamixel XM430 in position mode with a
// velocity profile: the set-point moves toward the target at most at the servo's speed, and a
// PD torque, limited to the stall torque, tracks the set-point.
#pragma once

#include <vector>

#include "core/types.h"

namespace locomod::sim {

class World;

/// The joint servos of one world. A torque servo, not a Bullet motor constraint: each
/// motor row costs a full articulated-body pass per physics step, and at this robot's size
/// they made the solver several times slower (docs/simulation.md, "Speed").
class JointServos {
 public:
  /// Starts with targets at the current joint positions.
  explicit JointServos(World& world);

  /// New position targets (sim convention, rad, already clamped), held until the next call.
  void command(const std::vector<double>& targets) { targets_ = targets; }
  const std::vector<double>& targets() const { return targets_; }
  /// Puts the set-points at the current joint positions (after World::reset_pose).
  void sync();
  /// Applies this physics step's torques; call before every World::step() (Bullet clears
  /// applied torques after each step).
  void apply();

 private:
  World& world_;
  std::vector<double> targets_;
  std::vector<double> setpoints_;
};

}  // namespace locomod::sim
