// The per-rollout Bullet world: the robot as a btMultiBody on a floating base, the scene's
// static bodies, the solver settings of the robot's JSON (MuJoCo's mjData to RobotModel's mjModel).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "core/types.h"
#include "sim/robot_model.h"
#include "sim/scene.h"
#include "sim/scene_builder.h"

class btBroadphaseInterface;
class btCollisionDispatcher;
class btCollisionObject;
class btCollisionShape;
class btDefaultCollisionConfiguration;
class btMultiBody;
class btMultiBodyConstraintSolver;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;

namespace locomod::sim {

/// One Bullet world holding one robot and one scene. Cheap to build (well under a
/// millisecond), so every rollout builds its own: nothing is shared between threads.
class World {
 public:
  /// com_offset shifts the body's centre of mass (link frame, m): the paper's S1 noise;
  /// body_mass_scale multiplies the body link's mass and inertia (a payload).
  World(const RobotModel& robot, const Scene& scene, const Eigen::Vector3d& com_offset = Eigen::Vector3d::Zero(),
        double body_mass_scale = 1);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Places the body (link frame of the URDF root) and sets the joints (sim convention, rad)
  /// with all velocities zero.
  /// An empty `joints` puts every joint at 0.
  void reset_pose(const Eigen::Isometry3d& body, const std::vector<double>& joints);
  /// While held, every physics step puts the body back at `pose` and zeroes its velocity;
  /// the legs move freely (the original hangs the body for its first second).
  void hold_body(const Eigen::Isometry3d& pose);
  void release_body();
  /// One physics step of dt().
  void step();

  double dt() const { return dt_; }
  int substeps() const { return substeps_; }  // physics steps per control step
  const RobotModel& robot() const { return robot_; }
  btMultiBody& multibody() { return *body_; }
  const btMultiBody& multibody() const { return *body_; }
  btMultiBodyDynamicsWorld& bullet() { return *world_; }
  const SceneBodies& scene() const { return *scene_; }

  /// World pose of a URDF link's frame (not its centre-of-mass frame).
  Eigen::Isometry3d link_pose(int link) const;
  /// Linear velocity of the body's link-frame origin, world frame.
  Eigen::Vector3d body_velocity() const;
  double joint_position(int joint) const;  // controller order, sim convention
  double joint_velocity(int joint) const;
  /// The collider of a URDF link, and the URDF link of a collider (-1 when not the robot's).
  const btCollisionObject* collider(int link) const;
  int link_of(const btCollisionObject* object) const;
  /// Collision group of the robot's colliders; rays that must not see the robot exclude it.
  static constexpr int kRobotGroup = 1 << 6;

 private:
  void build_robot(const Eigen::Vector3d& com_offset, double body_mass_scale);

  const RobotModel& robot_;
  double dt_;
  int substeps_;
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::unique_ptr<SceneBodies> scene_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;  // index = URDF link
  std::vector<Eigen::Isometry3d> com_;  // URDF link frame -> centre-of-mass frame, per link
  std::vector<Eigen::Isometry3d> com_inverse_;  // the same inverted, for the queries of every step
  bool held_ = false;
  Eigen::Isometry3d hold_pose_ = Eigen::Isometry3d::Identity();
};

}  // namespace locomod::sim
