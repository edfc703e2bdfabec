#include "server/evaluation/evaluation_runner.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "server/execution/controller_assembly.h"
#include "server/execution/rollout_service.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace locomod {

namespace {

/// What is fixed for the rollouts of one controller in one case.
struct CaseSetup {
  AssembledController prototype;   // copied by every rollout
  std::vector<sim::Scene> scenes;  // per sweep point
};

[[noreturn]] void fail(const EvalPlan& plan, const std::string& field, const std::string& what) {
  throw std::runtime_error(plan.path + ": field '" + field + "': " + what);
}

CaseSetup setup(const EvalPlan& plan, const EvalCase& c, ControllerSpec spec, bool strict,
                const PluginRegistry& plugins, const sim::RobotModel& robot) {
  const auto check = [&](const std::string& module, const std::string& field) {
    if (spec.has_module(module)) return true;
    if (strict)
      fail(plan, field, "no module '" + module + "' in " + spec.path + " (modules: " + spec.module_names() + ")");
    return false;
  };
  for (size_t i = 0; i < c.without.size(); ++i)
    if (check(c.without[i], c.field + ".without[" + std::to_string(i) + "]")) spec.remove_module(c.without[i]);
  std::vector<sim::ModuleEvent> removals;
  for (const auto& [module, t] : c.remove_at)
    if (check(module, c.field + ".remove_at." + module))
      removals.push_back({t, sim::ModuleEvent::Action::Remove, module});

  CaseSetup s{make_controller(spec, plugins, robot.layout), {}};
  // A removed module's later schedule events would name a module that is gone.
  std::vector<sim::ModuleEvent>& events = s.prototype.events;
  for (const sim::ModuleEvent& r : removals)
    events.erase(std::remove_if(events.begin(), events.end(),
                                [&](const sim::ModuleEvent& e) { return e.module == r.module && e.time_s > r.time_s; }),
                 events.end());
  events.insert(events.end(), removals.begin(), removals.end());
  for (const SweepPoint& p : c.points())
    s.scenes.push_back(sim::load_scene(c.scene, sim::SceneOverrides(p.begin(), p.end()), robot.scene_variables()));
  return s;
}

void run_one(const EvalCase& c, const sim::RobotModel& robot, const CaseSetup& s, EvalRollout& r) {
  sim::RolloutOptions options;
  options.seconds = c.seconds;
  options.stop_at_goal = c.stop_at_goal;
  options.seed = r.seed;
  std::shared_ptr<sim::Recorder> recorder;
  if (c.records(r.seed)) options.recorder = (recorder = std::make_shared<sim::Recorder>()).get();
  try {
    const ScoredRollout scored = run_scored_rollout(s.prototype, robot, s.scenes[r.point], options);
    r.metrics = scored.metrics;
    r.failure = scored.failure;
    r.rewards = rewards_json(scored);
    r.recording = recorder;
  } catch (const std::exception& e) {
    r.metrics.failed = 1;
    r.failure = e.what();
  }
}

}  // namespace

std::vector<EvalRollout> run_evaluation(const EvalPlan& plan, const PluginRegistry& plugins, ThreadPool& pool,
                                        const EvalProgress& progress) {
  const sim::RobotModel* robot = nullptr;
  try {
    robot = &sim::robot_model(plan.robot);
  } catch (const std::exception& e) {
    fail(plan, "robot", e.what());
  }
  const std::vector<EvalController> controllers = plan.controllers();
  // setups[controller][case]
  std::vector<std::vector<CaseSetup>> setups(controllers.size());
  std::vector<EvalRollout> rollouts;
  for (size_t k = 0; k < controllers.size(); ++k) {
    const ControllerSpec spec = read_controller_spec(controllers[k].path, controllers[k].modules);
    for (size_t ci = 0; ci < plan.cases.size(); ++ci) {
      const EvalCase& c = plan.cases[ci];
      setups[k].push_back(setup(plan, c, spec, k == 0, plugins, *robot));
      for (size_t p = 0; p < setups[k][ci].scenes.size(); ++p)
        for (uint64_t seed : c.seeds) rollouts.push_back({k, ci, p, seed, {}, {}, {}});
    }
  }

  std::mutex progress_mutex;
  size_t done = 0;
  std::vector<std::function<void()>> tasks;
  for (EvalRollout& r : rollouts)
    tasks.push_back([&, rollout = &r] {
      run_one(plan.cases[rollout->case_index], *robot, setups[rollout->controller][rollout->case_index], *rollout);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress) progress(done, rollouts.size(), *rollout);
    });
  pool.run_all(tasks);
  return rollouts;
}

}  // namespace locomod
