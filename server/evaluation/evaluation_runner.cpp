#include "server/evaluation/evaluation_runner.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/weight_set_io.h"
#include "sim/controller_assembly.h"

namespace locomod {

namespace {

[[noreturn]] void fail(const EvalPlan& plan, const std::string& field, const std::string& what) {
  throw std::runtime_error(plan.path + ": field '" + field + "': " + what);
}

/// The controller's files read, with each "replace" set in the place of the base or of the
/// module of its behaviour, or added as a module.
ControllerSpec controller_spec(const EvalController& c) {
  ControllerSpec spec = read_controller_spec(c.path, c.modules);
  for (const std::string& path : c.replace) {
    WeightSet w = read_weight_set(path);
    const auto same = std::find_if(spec.modules.begin(), spec.modules.end(),
                                   [&](const ControllerModuleSpec& m) { return m.name == w.behaviour; });
    if (w.behaviour == spec.base.behaviour) spec.base = std::move(w);
    else if (same != spec.modules.end()) same->weights = std::move(w), same->path = path;  // keeps its schedule
    else spec.modules.push_back({w.behaviour, path, std::move(w), {}});
  }
  return spec;
}

EvaluationSetup setup(const EvalPlan& plan, const EvalCase& c, ControllerSpec spec, bool strict) {
  const auto check = [&](const std::string& module, const std::string& field) {
    if (spec.has_module(module)) return true;
    if (strict)
      fail(plan, field, "no module '" + module + "' in " + spec.path + " (modules: " + spec.module_names() + ")");
    return false;
  };
  for (size_t i = 0; i < c.without.size(); ++i)
    if (check(c.without[i], c.field + ".without[" + std::to_string(i) + "]")) spec.remove_module(c.without[i]);
  EvaluationSetup s;
  for (const auto& [module, t] : c.remove_at)
    if (check(module, c.field + ".remove_at." + module)) s.remove_at[module] = t;
  s.controller = std::move(spec);
  s.scene = c.scene;
  for (const SweepPoint& p : c.points()) s.points.emplace_back(p.begin(), p.end());
  s.seconds = c.seconds;
  s.stop_at_goal = c.stop_at_goal;
  s.seeds = c.seeds;
  s.record = c.record;
  s.randomise = c.randomise;
  return s;
}

}  // namespace

EvaluationWork evaluation_work(const EvalPlan& plan) {
  EvaluationWork work;
  work.robot = plan.robot;
  const std::vector<EvalController> controllers = plan.controllers();
  for (size_t k = 0; k < controllers.size(); ++k) {
    const ControllerSpec spec = controller_spec(controllers[k]);
    for (const EvalCase& c : plan.cases) work.setups.push_back(setup(plan, c, spec, k == 0));
  }
  return work;
}

bool run_evaluation_batches(const std::string& id, const EvaluationWork& work, Executor& executor, size_t batch,
                            std::map<int, RolloutOutcome>& done,
                            const std::function<void(const std::vector<RolloutOutcome>&)>& batch_done,
                            const std::atomic<bool>* abandon) {
  const std::vector<EvaluationRolloutIndex> rollouts = work.rollouts();
  batch = std::max<size_t>(batch, 1);
  const size_t batches = (rollouts.size() + batch - 1) / batch;
  const auto stopped = [abandon] { return abandon && abandon->load(); };
  std::mutex mutex;  // guards next, done, error and the calls of batch_done
  size_t next = 0;
  std::exception_ptr error;
  const auto serve = [&] {
    for (;;) {
      std::vector<RolloutTask> tasks;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (error || next == batches || stopped()) return;
        const size_t b = next++;
        for (size_t k = b * batch; k < std::min(rollouts.size(), (b + 1) * batch); ++k)
          if (!done.count(int(k))) tasks.push_back({id, int(b), int(k), {}, rollouts[k].seed});
      }
      if (tasks.empty()) continue;
      try {
        std::vector<RolloutOutcome> outcomes = executor.run(id, work, tasks, abandon);
        std::lock_guard<std::mutex> lock(mutex);
        if (stopped()) return;  // an abandoned batch may be partial: it is dropped whole
        for (const RolloutOutcome& o : outcomes) done[o.k] = o;
        if (batch_done) batch_done(outcomes);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  // Two batches in flight: while the last rollouts of one run, the next one's fill the workers
  // they leave idle (rollouts that stop at the goal differ a lot in length).
  std::thread second(serve);
  serve();
  second.join();
  if (error) std::rethrow_exception(error);
  if (stopped()) return false;
  executor.forget(id);
  return true;
}

namespace {

EvalRollout measured(const EvalPlan& plan, const EvaluationRolloutIndex& at, const RolloutOutcome& outcome) {
  EvalRollout r;
  r.controller = at.setup / plan.cases.size();
  r.case_index = at.setup % plan.cases.size();
  r.point = at.point;
  r.seed = at.seed;
  r.metrics = outcome.metrics;
  r.failure = outcome.failure;
  r.rewards = outcome.rewards;
  if (!outcome.recording.is_null()) r.recording = std::make_shared<const nlohmann::json>(outcome.recording);
  return r;
}

}  // namespace

EvalRollout eval_rollout(const EvalPlan& plan, const EvaluationWork& work, int index, const RolloutOutcome& outcome) {
  return measured(plan, work.rollouts().at(size_t(index)), outcome);
}

std::vector<EvalRollout> eval_rollouts(const EvalPlan& plan, const EvaluationWork& work,
                                       const std::map<int, RolloutOutcome>& outcomes) {
  const std::vector<EvaluationRolloutIndex> rollouts = work.rollouts();
  std::vector<EvalRollout> out;
  for (size_t k = 0; k < rollouts.size(); ++k) out.push_back(measured(plan, rollouts[k], outcomes.at(int(k))));
  return out;
}

std::vector<EvalRollout> run_evaluation(const EvalPlan& plan, Executor& executor, const EvalProgress& progress,
                                        size_t batch) {
  const EvaluationWork work = evaluation_work(plan);
  const size_t total = work.rollouts().size();
  std::map<int, RolloutOutcome> done;
  size_t finished = 0;
  run_evaluation_batches("eval:" + plan.name, work, executor, batch, done, [&](const std::vector<RolloutOutcome>& outcomes) {
    for (const RolloutOutcome& o : outcomes)
      if (progress) progress(++finished, total, eval_rollout(plan, work, o.k, o));
  });
  return eval_rollouts(plan, work, done);
}

}  // namespace locomod
