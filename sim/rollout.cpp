#include "sim/rollout.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "sim/activation_schedule.h"
#include "sim/metrics.h"
#include "sim/recorder.h"
#include "sim/sensors.h"
#include "sim/servo.h"
#include "sim/world.h"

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

RolloutResult run_rollout(const RobotModel& robot, const Scene& scene, Controller& controller,
                          const RolloutOptions& options) {
  if (controller.layout().leg_count() != robot.leg_count() ||
      controller.layout().joint_count() != robot.joint_count())
    throw std::invalid_argument("rollout: the controller drives " + std::to_string(controller.layout().leg_count()) +
                                " legs of " + std::to_string(controller.layout().joints_per_leg()) +
                                " joints, robot '" + robot.config.name + "' has " + std::to_string(robot.leg_count()) +
                                " legs and " + std::to_string(robot.joint_count()) + " joints");
  ActivationSchedule activation(scene, options.events, controller);

  // The seed fixes the CPG start phase (the original drew 300 + U{1..300} warm-up steps) and
  // the centre-of-mass noise.
  std::mt19937_64 rng(options.seed);
  controller.reset(300 + std::uniform_int_distribution<int>(1, 300)(rng));
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();
  if (scene.com_noise_std > 0) {
    std::normal_distribution<double> noise(0.0, scene.com_noise_std);
    for (int i = 0; i < 3; ++i) com_offset[i] = noise(rng);
  }

  World world(robot, scene, com_offset);
  const double ground_z = ground_below(world, scene.start_position[0], scene.start_position[1], kProbeTop);
  const double control_dt = 1.0 / robot.config.physics.controller_rate_hz;
  const int steps = static_cast<int>(std::lround(options.seconds / control_dt));

  activation.start(controller);

  // The first targets decide the pose the robot is placed in, so the servos start on target.
  Eigen::Isometry3d start = drop_pose(world, scene, {});
  const SceneWaypoint* target = activation.track(0.0, start.translation().x(), start.translation().y(), controller);
  // The controller's own targets, kept for the recorder (it returns them by reference).
  const JointTargets* sent = &controller.step(Sensors(world).read(0.0, target).frame);
  std::vector<double> q;
  robot.to_sim(*sent, q);
  start = drop_pose(world, scene, q);
  world.reset_pose(start, q);
  world.hold_body(start);
  JointServos servos(world);
  Sensors sensors(world);
  Observation obs = sensors.read(0.0, target);
  MetricsAccumulator metrics(obs, ground_z, options.settle_s, scene.goal);
  if (options.recorder) options.recorder->begin(robot, scene);

  const double lowest_surface = world.scene().lowest_z();
  RolloutResult result;
  int step = 0;
  for (; step < steps; ++step) {
    const double t = step * control_dt;
    if (step > 0) {
      target = activation.advance(t, obs.frame.position[0], obs.frame.position[1], controller);
      obs = sensors.read(t, target);
      sent = &controller.step(obs.frame);
      robot.to_sim(*sent, q);
    }
    metrics.add(obs);
    if (options.stop_at_goal && metrics.reached_goal()) break;
    if (options.recorder) options.recorder->record(obs.frame, *sent, controller.contributions(), world);
    servos.command(q);
    for (int k = 0; k < world.substeps(); ++k) {
      if (t + k * world.dt() >= options.hold_s) world.release_body();
      servos.apply();
      world.step();
    }
    result.failure = blow_up(world, start.translation());
    if (result.failure.empty()) result.failure = fell_off(world, lowest_surface);
    if (!result.failure.empty()) break;
  }
  const double end_t = (step + (result.failure.empty() ? 0 : 1)) * control_dt;
  // Ended early, the last observation stands for the end: after a blow-up the state is garbage,
  // and at the goal (stop_at_goal) that observation is the end.
  const Observation end =
      step < steps
          ? obs
          : sensors.read(end_t, activation.track(end_t, obs.frame.position[0], obs.frame.position[1], controller));
  result.metrics = metrics.finish(end, step);
  result.metrics.duration_s = end_t;
  result.metrics.failed = result.failure.empty() ? 0 : 1;
  return result;
}

}  // namespace locomod::sim
