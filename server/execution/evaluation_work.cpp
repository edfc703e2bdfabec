#include "server/execution/evaluation_work.h"

#include <algorithm>
#include <stdexcept>

#include "core/weight_set_io.h"
#include "server/execution/rollout_service.h"
#include "sim/recorder.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace locomod {

namespace {

constexpr const char* kFormat = "locomod.eval-work";

nlohmann::json to_json(const ControllerSpec& spec) {
  nlohmann::json modules = nlohmann::json::array();
  for (const ControllerModuleSpec& m : spec.modules)
    modules.push_back(
        {{"name", m.name}, {"path", m.path}, {"weights", to_json(m.weights)}, {"active", m.active_intervals_s}});
  return {{"path", spec.path}, {"base", to_json(spec.base)}, {"modules", modules}};
}

ControllerSpec controller_spec_from_json(const nlohmann::json& j, const std::string& origin) {
  ControllerSpec spec;
  spec.path = j.at("path").get<std::string>();
  spec.base = weight_set_from_json(j.at("base"), origin + ".base");
  for (const nlohmann::json& m : j.at("modules"))
    spec.modules.push_back({m.at("name").get<std::string>(), m.at("path").get<std::string>(),
                            weight_set_from_json(m.at("weights"), origin + ".modules"),
                            m.at("active").get<std::vector<std::pair<double, double>>>()});
  return spec;
}

}  // namespace

std::vector<EvaluationRolloutIndex> EvaluationWork::rollouts() const {
  std::vector<EvaluationRolloutIndex> out;
  for (size_t s = 0; s < setups.size(); ++s)
    for (size_t p = 0; p < setups[s].points.size(); ++p)
      for (uint64_t seed : setups[s].seeds) out.push_back({s, p, seed});
  return out;
}

bool is_evaluation_work(const nlohmann::json& j) { return j.is_object() && j.value("format", "") == kFormat; }

nlohmann::json to_json(const EvaluationWork& work) {
  nlohmann::json setups = nlohmann::json::array();
  for (const EvaluationSetup& s : work.setups) {
    setups.push_back({{"controller", to_json(s.controller)},
                      {"remove_at", s.remove_at},
                      {"scene", s.scene},
                      {"points", s.points},
                      {"seconds", s.seconds},
                      {"stop_at_goal", s.stop_at_goal},
                      {"seeds", s.seeds},
                      {"record", s.record}});
    if (s.randomise.any()) setups.back()["randomise"] = sim::to_json(s.randomise);
  }
  return {{"format", kFormat}, {"robot", work.robot}, {"setups", setups}};
}

EvaluationWork evaluation_work_from_json(const nlohmann::json& j) {
  try {
    EvaluationWork work;
    work.robot = j.at("robot").get<std::string>();
    for (const nlohmann::json& s : j.at("setups")) {
      EvaluationSetup e;
      e.controller = controller_spec_from_json(s.at("controller"), "setups[" + std::to_string(work.setups.size()) + "]");
      e.remove_at = s.at("remove_at").get<std::map<std::string, double>>();
      e.scene = s.at("scene").get<std::string>();
      e.points = s.at("points").get<std::vector<std::map<std::string, double>>>();
      e.seconds = s.at("seconds").get<double>();
      e.stop_at_goal = s.at("stop_at_goal").get<bool>();
      e.seeds = s.at("seeds").get<std::vector<uint64_t>>();
      e.record = s.at("record").get<std::vector<uint64_t>>();
      if (s.contains("randomise")) {
        std::vector<sim::RandomisationProblem> problems;
        e.randomise = sim::randomisation_from_json(s["randomise"], "randomise", problems);
        if (!problems.empty())
          throw std::runtime_error("evaluation work: " + problems.front().first + ": " + problems.front().second);
      }
      work.setups.push_back(std::move(e));
    }
    return work;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("evaluation work: ") + e.what());
  }
}

/// What is fixed for the rollouts of one setup: the controller every rollout copies, and the
/// scene of every sweep point.
struct EvaluationContext::Setup {
  AssembledController prototype;
  std::vector<sim::Scene> scenes;
};

EvaluationContext::EvaluationContext(EvaluationWork work, std::shared_ptr<const PluginRegistry> plugins)
    : work_(std::move(work)), robot_(&sim::robot_model(work_.robot)), rollouts_(work_.rollouts()) {
  const sim::RobotModel& robot = *robot_;
  for (const EvaluationSetup& s : work_.setups) {
    Setup setup{make_controller(s.controller, *plugins, robot.layout), {}};
    // A removed module's later schedule events would name a module that is gone.
    std::vector<sim::ModuleEvent>& events = setup.prototype.events;
    for (const auto& [module, t] : s.remove_at) {
      const auto later = [&, m = module, t = t](const sim::ModuleEvent& e) { return e.module == m && e.time_s > t; };
      events.erase(std::remove_if(events.begin(), events.end(), later), events.end());
    }
    for (const auto& [module, t] : s.remove_at) events.push_back({t, sim::ModuleEvent::Action::Remove, module});
    for (const auto& p : s.points)
      setup.scenes.push_back(sim::load_scene(s.scene, sim::SceneOverrides(p.begin(), p.end()), robot.scene_variables()));
    setups_.push_back(std::move(setup));
  }
}

EvaluationContext::~EvaluationContext() = default;

RolloutOutcome EvaluationContext::run(const RolloutTask& task) const {
  RolloutOutcome out;
  out.iteration = task.iteration;
  out.k = task.k;
  try {
    if (task.k < 0 || size_t(task.k) >= rollouts_.size())
      throw std::invalid_argument("no rollout " + std::to_string(task.k) + " in this evaluation");
    const EvaluationRolloutIndex& r = rollouts_[size_t(task.k)];
    const EvaluationSetup& s = work_.setups[r.setup];
    sim::RolloutOptions options;
    options.seconds = s.seconds;
    options.stop_at_goal = s.stop_at_goal;
    options.seed = r.seed;
    options.randomise = s.randomise;
    sim::Recorder recorder;
    if (std::count(s.record.begin(), s.record.end(), r.seed)) options.recorder = &recorder;
    const ScoredRollout scored =
        run_scored_rollout(setups_[r.setup].prototype, *robot_, setups_[r.setup].scenes[r.point], options);
    out.metrics = scored.metrics;
    out.failure = scored.failure;
    out.rewards = rewards_json(scored);
    if (options.recorder) out.recording = recorder.to_json();
  } catch (const std::exception& e) {
    out.metrics.failed = 1;
    out.failure = e.what();
  }
  return out;
}

}  // namespace locomod
