#include "server/evaluation/plan_evaluation.h"

#include <algorithm>

#include "core/json_intake.h"
#include "server/evaluation/evaluation_learning.h"

namespace locomod {

PlanFile read_plan_file(const std::string& path, const std::string& robot, const EvalLimits& limits) {
  PlanFile f{read_eval_plan(path, limits), parse_eval_plan(read_json_file(path), path, names_as_written(), limits)};
  if (!robot.empty()) f.plan.robot = f.written.robot = robot;
  return f;
}

EvalReport evaluate_plan(const PlanFile& file, const std::string& out, Executor& executor, const EvalProgress& progress,
                         const std::function<void(const std::string&)>& warn, double recording_quota) {
  const std::vector<LearningCurves> learning = plan_learning(file.plan, file.written);
  // Batches of a few rollouts per worker keep every worker busy to a batch's last rollouts.
  const std::vector<EvalRollout> rollouts =
      run_evaluation(file.plan, executor, progress, std::max<size_t>(kEvalBatch, 4 * size_t(executor.workers())));
  return write_evaluation_report(out, file.written, rollouts, learning, warn, recording_quota);
}

}  // namespace locomod
