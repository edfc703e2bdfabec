// A robot standing in a scene, moved one control period at a time by joint targets: the physics
// half of a rollout. run_rollout drives it with a Controller in the same process; `locomod
// sim-robot` with targets that arrive from another process, as a real robot would receive them.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/robot_model.h"
#include "sim/rollout_randomisation.h"
#include "sim/scene.h"
#include "sim/sensors.h"
#include "sim/servo.h"
#include "sim/world.h"

namespace locomod::sim {

/// One robot in one scene. Use: hang(), read the first targets' observation with
/// read_hanging(), place() with those targets, then read() and advance() once per control step.
class RobotInScene {
 public:
  /// com_offset shifts the body's centre of mass (the scene's noise, drawn by the caller);
  /// `variation` changes the robot itself for this rollout (rollout_randomisation.h), its
  /// com_offset added to the noise.
  RobotInScene(const RobotModel& robot, const Scene& scene, const Eigen::Vector3d& com_offset,
               const RobotVariation& variation = {});

  /// Puts the robot above its start with every joint at 0; returns where its body is.
  Eigen::Vector3d hang();
  /// What the hanging robot senses: the observation a controller's first step reads.
  Observation read_hanging(const SceneWaypoint* target);
  /// Stands the robot with joints q (URDF convention) on whatever is below its start, its body
  /// held still until advance() passes hold_s.
  void place(const std::vector<double>& q);
  /// The robot's sensors at time t (call once per control step: slip is a difference).
  Observation read(double t, const SceneWaypoint* target);
  /// One control period from time t with joint targets q (URDF convention, clamped). Returns
  /// why the physics failed (a blow-up, a fall off the scene), empty when it did not.
  std::string advance(double t, const std::vector<double>& q, double hold_s);

  World& world() { return world_; }
  const World& world() const { return world_; }
  /// Height of the ground under the start, m.
  double ground_z() const { return ground_z_; }
  double control_dt() const { return control_dt_; }

 private:
  const Scene& scene_;
  RobotVariation variation_;
  World world_;
  double ground_z_ = 0;
  double control_dt_ = 0;
  double lowest_surface_ = 0;
  Eigen::Isometry3d start_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<JointServos> servos_;
  std::unique_ptr<Sensors> sensors_;
};

}  // namespace locomod::sim
