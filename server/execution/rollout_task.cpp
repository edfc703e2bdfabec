#include "server/execution/rollout_task.h"

#include <exception>
#include <optional>
#include <stdexcept>

#include "core/metrics_json.h"
#include "server/execution/controller_assembly.h"
#include "server/execution/rollout_service.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace locomod {

uint64_t rollout_seed(uint64_t job_seed, int iteration, int k) {
  // splitmix64 folded over the three numbers: well mixed, and the same on every machine.
  uint64_t x = job_seed;
  for (const uint64_t part : {uint64_t(uint32_t(iteration)), uint64_t(uint32_t(k))}) {
    x += 0x9E3779B97F4A7C15ull + part;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    x ^= x >> 31;
  }
  return x;
}

std::map<std::string, double> rollout_scene_params(const TrainingJob& job, uint64_t seed) {
  // A stream of its own (k = -1 is no rollout's), so the draws leave the CPG's start phase as it was.
  std::map<std::string, double> params = job.scene_params;
  int i = 0;
  for (const auto& [name, range] : job.scene_ranges) {
    const double u = double(rollout_seed(seed, i++, -1) >> 11) * 0x1.0p-53;  // uniform in [0, 1)
    params[name] = range.first + u * (range.second - range.first);
  }
  return params;
}

nlohmann::json to_json(const RolloutTask& t) {
  return {{"job", t.job_id}, {"iteration", t.iteration}, {"k", t.k}, {"weights", t.weights}, {"seed", t.seed}};
}

RolloutTask rollout_task_from_json(const nlohmann::json& j) {
  return {j.at("job").get<std::string>(), j.at("iteration").get<int>(), j.at("k").get<int>(),
          j.at("weights").get<std::vector<double>>(), j.at("seed").get<uint64_t>()};
}

nlohmann::json to_json(const RolloutOutcome& o) {
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& [name, value] : o.reward.terms) terms.push_back({name, value});
  return {{"iteration", o.iteration}, {"k", o.k},          {"reward", o.reward.total},
          {"terms", terms},           {"metrics", to_json(o.metrics)}, {"failure", o.failure}};
}

RolloutOutcome rollout_outcome_from_json(const nlohmann::json& j) {
  RolloutOutcome o;
  o.iteration = j.at("iteration").get<int>();
  o.k = j.at("k").get<int>();
  o.reward.total = j.at("reward").get<double>();
  for (const nlohmann::json& t : j.at("terms")) o.reward.terms.emplace_back(t.at(0).get<std::string>(), t.at(1).get<double>());
  o.metrics = metrics_from_json(j.at("metrics"));
  o.failure = j.at("failure").get<std::string>();
  return o;
}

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

}  // namespace

struct RolloutContext::World {
  const sim::RobotModel* robot;
  sim::Scene scene;
};

RolloutContext::RolloutContext(TrainingJob job, std::shared_ptr<const PluginRegistry> plugins)
    : job_(std::move(job)), plugins_(std::move(plugins)) {
  auto w = std::make_unique<World>();
  w->robot = &sim::robot_model(job_.robot);
  // Also checks the randomised parameters' names before any rollout runs.
  w->scene = sim::load_scene(job_.scene, rollout_scene_params(job_, 0), w->robot->scene_variables());
  world_ = std::move(w);
  // Every frozen module's params are checked here, so that no rollout fails on them.
  make_controller(controller_spec(job_, job_.initial.weights), *plugins_, world_->robot->layout);
}

RolloutContext::~RolloutContext() = default;

RolloutOutcome RolloutContext::run(const RolloutTask& task) const {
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
