#include "sim/robot_in_scene.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace locomod::sim {
namespace {

// Gap between the lowest foot and the ground when the robot is placed.
constexpr double kDropClearance = 0.002;
// Ground probes start this high above z = 0 (below any bar the robot must pass under).
constexpr double kProbeTop = 0.12;
// Beyond these the physics has blown up (MORF walks at a few cm/s).
constexpr double kMaxSpeed = 20.0;        // m/s, body
constexpr double kMaxJointSpeed = 200.0;  // rad/s
constexpr double kMaxTravel = 50.0;       // m from the start
// A body this far below the scene's lowest surface has fallen off it: nothing will stop it.
constexpr double kFallOffDepth = 1.0;  // m

// Height of whatever is below (x, y, top), 0 when nothing is.
double ground_below(World& world, double x, double y, double top) {
  const btVector3 from(x, y, top), to(x, y, top - 10);
  btCollisionWorld::ClosestRayResultCallback ray(from, to);
  ray.m_collisionFilterMask = btBroadphaseProxy::AllFilter ^ World::kRobotGroup;
  world.bullet().rayTest(from, to, ray);
  return ray.hasHit() ? ray.m_hitPointWorld.z() : 0.0;
}

/// The body pose at which, with joints at q, the shape closest to the ground below it hangs
/// just above it: a foot when the robot stands, the body or a shank with legs held up (feet
/// may stand on different levels, e.g. on a plate).
Eigen::Isometry3d drop_pose(World& world, const Scene& scene, const std::vector<double>& q) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(scene.start_position[0], scene.start_position[1], 0);
  pose.rotate(Eigen::AngleAxisd(scene.start_yaw, Eigen::Vector3d::UnitZ()));
  world.reset_pose(pose, q);
  if (scene.start_position[2] != 0) {
    pose.translation().z() = scene.start_position[2];
    return pose;
  }
  const std::vector<UrdfLink>& links = world.robot().urdf.links;
  double lift = -1e9;
  for (size_t link = 0; link < links.size(); ++link)
    for (const UrdfShape& shape : links[link].shapes) {
      const Eigen::Vector3d p = lowest_point(shape, world.link_pose(int(link)) * shape.origin);
      // Probe from the body's level: overhead bars must not count as ground.
      lift = std::max(lift, ground_below(world, p.x(), p.y(), kProbeTop) - p.z());
    }
  pose.translation().z() = lift + kDropClearance;
  return pose;
}

std::string blow_up(const World& world, const Eigen::Vector3d& start) {
  const Eigen::Vector3d p = world.link_pose(0).translation();
  const Eigen::Vector3d v = world.body_velocity();
  if (!p.allFinite() || !v.allFinite()) return "physics blew up: body state is not finite";
  if (v.norm() > kMaxSpeed) return "physics blew up: body speed " + std::to_string(v.norm()) + " m/s";
  if ((p - start).norm() > kMaxTravel)
    return "physics blew up: body flung " + std::to_string((p - start).norm()) + " m";
  for (int j = 0; j < world.robot().joint_count(); ++j)
    if (!std::isfinite(world.joint_velocity(j)) || std::abs(world.joint_velocity(j)) > kMaxJointSpeed)
      return "physics blew up: joint " + std::to_string(j) + " speed " + std::to_string(world.joint_velocity(j)) +
             " rad/s";
  return "";
}

// `lowest` is the scene's lowest surface (SceneBodies::lowest_z), fixed for the whole rollout.
std::string fell_off(const World& world, double lowest) {
  const Eigen::Vector3d p = world.link_pose(0).translation();
  if (!(p.z() < lowest - kFallOffDepth)) return "";
  if (std::isinf(lowest)) return "fell off the scene: it has no surface to stand on";
  char where[160];
  std::snprintf(where, sizeof where, "fell off the scene at x %.2f, y %.2f (body z %.2f m, its lowest surface %.2f m)",
                p.x(), p.y(), p.z(), lowest);
  return where;
}

}  // namespace

RobotInScene::RobotInScene(const RobotModel& robot, const Scene& scene, const Eigen::Vector3d& com_offset,
                           const RobotVariation& variation)
    : scene_(scene),
      variation_(variation),
      world_(robot, scene, com_offset + Eigen::Vector3d(variation.com_offset.data()), variation.body_mass_scale) {
  ground_z_ = ground_below(world_, scene.start_position[0], scene.start_position[1], kProbeTop);
  control_dt_ = 1.0 / robot.config.physics.controller_rate_hz;
  lowest_surface_ = world_.scene().lowest_z();
}

Eigen::Vector3d RobotInScene::hang() { return drop_pose(world_, scene_, {}).translation(); }

Observation RobotInScene::read_hanging(const SceneWaypoint* target) { return Sensors(world_).read(0.0, target); }

void RobotInScene::place(const std::vector<double>& q) {
  start_ = drop_pose(world_, scene_, q);
  world_.reset_pose(start_, q);
  world_.hold_body(start_);
  servos_ = std::make_unique<JointServos>(world_, variation_.servo_gain_scale, variation_.servo_latency_steps);
  sensors_ = std::make_unique<Sensors>(world_);
}

Observation RobotInScene::read(double t, const SceneWaypoint* target) { return sensors_->read(t, target); }

std::string RobotInScene::advance(double t, const std::vector<double>& q, double hold_s) {
  servos_->command(q);
  for (int k = 0; k < world_.substeps(); ++k) {
    if (t + k * world_.dt() >= hold_s) world_.release_body();
    servos_->apply();
    world_.step();
  }
  std::string failure = blow_up(world_, start_.translation());
  if (failure.empty()) failure = fell_off(world_, lowest_surface_);
  return failure;
}

}  // namespace locomod::sim
