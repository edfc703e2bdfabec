#include "server/execution/rollout_request.h"

#include "core/metrics_json.h"
#include "sim/controller_assembly.h"

namespace locomod {

nlohmann::json RequestedRollout::to_json() const {
  nlohmann::json j = locomod::to_json(result.metrics);
  j["failure"] = result.failure;
  j["scene"] = scene;
  j["seed"] = seed;
  j["rewards"] = rewards_json(result);
  return j;
}

RequestedRollout run_rollout_request(const RolloutRequest& request, const PluginRegistry& plugins,
                                     sim::Recorder* recorder) {
  const sim::RobotModel& robot = sim::robot_model(request.robot);
  const sim::Scene scene = sim::load_scene(request.scene, request.overrides, robot.scene_variables());
  const ControllerSpec spec = read_controller_spec(request.controller, request.modules);
  warn_other_robot(spec, robot.config.name);
  const AssembledController assembled = make_controller(spec, plugins, robot.layout);
  sim::RolloutOptions options;
  options.seconds = request.seconds;
  options.seed = request.seed;
  options.stop_at_goal = request.stop_at_goal;
  options.events = request.removals;
  options.recorder = recorder;
  return {scene.name, request.seed, run_scored_rollout(assembled, robot, scene, options)};
}

}  // namespace locomod
