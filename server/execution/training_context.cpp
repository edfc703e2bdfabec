#include "server/execution/training_context.h"

#include <algorithm>
#include <exception>
#include <optional>
#include <stdexcept>

#include "sim/controller_assembly.h"
#include "server/execution/rollout_service.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace locomod {

namespace {

// The job's controller with `candidate` as the learned set: the base itself, or one more
// module on the frozen base and modules.
ControllerSpec controller_spec(const TrainingJob& job, const std::vector<double>& candidate) {
  ControllerSpec spec;
  spec.path = "job '" + job.name + "'";
  const WeightSet learned = job.learned_set(candidate);
  spec.base = job.learns_base() ? learned : job.base;
  for (const WeightSet& m : job.modules) spec.modules.push_back({m.behaviour, spec.path, m, {}});
  if (!job.learns_base()) spec.modules.push_back({job.behaviour, spec.path, learned, {}});
  return spec;
}

/// modules_off may only name the job's frozen modules: drawing the learned one off would score
/// weights that did not run.
void require_modules_off_exist(const TrainingJob& job) {
  std::string names;
  for (const WeightSet& m : job.modules) names += (names.empty() ? "" : ", ") + m.behaviour;
  for (const auto& [name, p] : job.randomise.modules_off) {
    const bool frozen = std::any_of(job.modules.begin(), job.modules.end(),
                                    [&](const WeightSet& m) { return m.behaviour == name; });
    if (!frozen)
      throw std::invalid_argument("field 'randomise.modules_off." + name + "': the job has no module '" + name +
                                  "' (its modules: " + (names.empty() ? "none" : names) + ")");
  }
}

}  // namespace

struct TrainingContext::World {
  const sim::RobotModel* robot;
  sim::Scene scene;
};

TrainingContext::TrainingContext(TrainingJob job, std::shared_ptr<const PluginRegistry> plugins)
    : job_(std::move(job)), plugins_(std::move(plugins)) {
  auto w = std::make_unique<World>();
  w->robot = &sim::robot_model(job_.robot);
  // Also checks the randomised parameters' names before any rollout runs.
  w->scene = sim::load_scene(job_.scene, rollout_scene_params(job_, 0), w->robot->scene_variables());
  world_ = std::move(w);
  // Every frozen module's params are checked here, so that no rollout fails on them.
  make_controller(controller_spec(job_, job_.initial.weights), *plugins_, world_->robot->layout);
  require_modules_off_exist(job_);
}

TrainingContext::~TrainingContext() = default;

RolloutOutcome TrainingContext::run(const RolloutTask& task) const {
  RolloutOutcome out;
  out.iteration = task.iteration;
  out.k = task.k;
  try {
    if (task.weights.size() != job_.initial.weights.size())
      throw std::invalid_argument("task has " + std::to_string(task.weights.size()) + " weights, expected " +
                                  std::to_string(job_.initial.weights.size()));
    const AssembledController controller = make_controller(controller_spec(job_, task.weights), *plugins_, world_->robot->layout);
    sim::RolloutOptions options;
    options.seconds = job_.rollout_seconds;
    options.seed = task.seed;
    options.randomise = job_.randomise;
    std::optional<sim::Scene> drawn;
    if (!job_.scene_ranges.empty()) drawn = sim::load_scene(job_.scene, rollout_scene_params(job_, task.seed), world_->robot->scene_variables());
    const ScoredRollout r = run_scored_rollout(controller, *world_->robot, drawn ? *drawn : world_->scene, options);
    out.metrics = r.metrics;
    out.failure = r.failure;
    if (const RewardBreakdown* reward = r.reward_of(job_.behaviour)) out.reward = *reward;
  } catch (const std::exception& e) {
    out.failure = e.what();
  }
  return out;
}

}  // namespace locomod
