#include "sim/rollout.h"

#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>

#include "sim/activation_schedule.h"
#include "sim/metrics.h"
#include "sim/recorder.h"
#include "sim/robot_in_scene.h"
#include "sim/start_phases.h"

namespace locomod::sim {
namespace {

void require_fit(const Controller& controller, const RobotModel& robot) {
  if (controller.layout().leg_count() == robot.leg_count() && controller.layout().joint_count() == robot.joint_count())
    return;
  throw std::invalid_argument("rollout: the controller drives " + std::to_string(controller.layout().leg_count()) +
                              " legs of " + std::to_string(controller.layout().joints_per_leg()) + " joints, robot '" +
                              robot.config.name + "' has " + std::to_string(robot.leg_count()) + " legs and " +
                              std::to_string(robot.joint_count()) + " joints");
}

}  // namespace

StartDraws start_draws(uint64_t seed, double com_noise_std) {
  std::mt19937_64 rng(seed);
  StartDraws d;
  d.warmup_steps = 300 + draw_start_phase(rng);
  if (com_noise_std > 0) {
    std::normal_distribution<double> noise(0.0, com_noise_std);
    for (int i = 0; i < 3; ++i) d.com_offset[i] = noise(rng);
  }
  return d;
}

RolloutResult run_rollout(const RobotModel& robot, const Scene& given_scene, Controller& controller,
                          const RolloutOptions& options) {
  // Only a randomised rollout copies its scene: the others run on the caller's as they always did.
  const RolloutVariation variation = draw_variation(options.randomise, options.seed);
  std::optional<Scene> varied;
  if (options.randomise.any()) varied = varied_scene(given_scene, variation);
  const Scene& scene = varied ? *varied : given_scene;

  require_fit(controller, robot);
  std::vector<ModuleEvent> events = options.events;
  for (const std::string& module : variation.modules_off) events.push_back({0.0, ModuleEvent::Action::Disable, module});
  ActivationSchedule activation(scene, events, controller);
  const StartDraws start = start_draws(options.seed, scene.com_noise_std);
  controller.reset(start.warmup_steps);
  RobotInScene robot_in_scene(robot, scene, start.com_offset, variation.robot);
  const int steps = static_cast<int>(std::lround(options.seconds / robot_in_scene.control_dt()));

  activation.start(controller);

  // The first targets decide the pose the robot is placed in, so the servos start on target.
  const Eigen::Vector3d hanging = robot_in_scene.hang();
  const SceneWaypoint* target = activation.track(0.0, hanging.x(), hanging.y(), controller);
  // The controller's own targets, kept for the recorder (it returns them by reference).
  const JointTargets* sent = &controller.step(robot_in_scene.read_hanging(target).frame);
  std::vector<double> q;
  robot.to_sim(*sent, q);
  robot_in_scene.place(q);
  Observation obs = robot_in_scene.read(0.0, target);
  MetricsAccumulator metrics(obs, robot_in_scene.ground_z(), options.settle_s, scene.goal);
  if (options.recorder) options.recorder->begin(robot, scene);

  RolloutResult result;
  int step = 0;
  for (; step < steps; ++step) {
    const double t = step * robot_in_scene.control_dt();
    if (step > 0) {
      target = activation.advance(t, obs.frame.position[0], obs.frame.position[1], controller);
      obs = robot_in_scene.read(t, target);
      sent = &controller.step(obs.frame);
      robot.to_sim(*sent, q);
    }
    metrics.add(obs);
    if (options.stop_at_goal && metrics.reached_goal()) break;
    if (options.recorder) options.recorder->record(obs.frame, *sent, controller.contributions(), robot_in_scene.world());
    result.failure = robot_in_scene.advance(t, q, options.hold_s);
    if (!result.failure.empty()) break;
  }
  const double end_t = (step + (result.failure.empty() ? 0 : 1)) * robot_in_scene.control_dt();
  // Ended early, the last observation stands for the end: after a blow-up the state is garbage,
  // and at the goal (stop_at_goal) that observation is the end.
  const Observation end =
      step < steps
          ? obs
          : robot_in_scene.read(end_t, activation.track(end_t, obs.frame.position[0], obs.frame.position[1], controller));
  result.metrics = metrics.finish(end, step);
  result.metrics.duration_s = end_t;
  result.metrics.failed = result.failure.empty() ? 0 : 1;
  return result;
}

}  // namespace locomod::sim
