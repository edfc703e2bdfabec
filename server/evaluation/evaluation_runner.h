// Running an evaluation plan: every controller x case x sweep point x seed, as rollouts of one
// job on an Executor (the local pool or Redis workers), batch by batch.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.h"
#include "server/evaluation/evaluation_plan.h"
#include "server/execution/evaluation_work.h"
#include "server/execution/executor.h"

namespace locomod {

/// One rollout of an evaluation: which controller, case, sweep point and seed, and what it
/// measured.
struct EvalRollout {
  size_t controller = 0;  // index into plan.controllers()
  size_t case_index = 0;
  size_t point = 0;  // index into plan.cases[case_index].points()
  uint64_t seed = 0;
  RolloutMetrics metrics{};
  std::string failure;  // empty unless physics blew up, the robot fell off or the rollout threw
  std::shared_ptr<const nlohmann::json> recording;  // sim::Recorder's JSON, when the case records this seed
  nlohmann::json rewards{};  // each behaviour's reward and terms (rewards_json); empty when failed
};

/// Told after every finished rollout (calls are serialised; a batch's rollouts in plan order).
using EvalProgress = std::function<void(size_t done, size_t total, const EvalRollout& rollout)>;

/// The plan's rollouts as the executor's unit of work, in plan order (controller, case, point,
/// seed): reads every controller's files once, takes each case's "without" modules out and puts
/// each "replace" set in. Modules named by a case's "without" or "remove_at" must exist in the
/// plan's controller (a baseline that lacks them simply runs without them); otherwise throws
/// std::runtime_error naming the plan and the field.
EvaluationWork evaluation_work(const EvalPlan& plan);

/// Rollouts run per call of Executor::run when nothing else is asked: a batch is what an
/// evaluation commits and reports at once, and its turn when it shares workers with jobs.
constexpr size_t kEvalBatch = 16;

/// Runs on `executor`, under the job id `id`, every rollout of `work` that `done` (rollout
/// index -> outcome) lacks, in batches of `batch` consecutive rollouts (batch b holds rollouts
/// b * batch ...; its tasks' iteration is b), two batches in flight. After each batch its
/// outcomes are added to `done` and `batch_done` is told them (calls serialised, batches in the
/// order they finish). The seed of a rollout is the plan's seed itself, so results do not
/// depend on the executor, the batch size or a restart. Returns false when `abandon` stopped it
/// (unfinished batches are dropped); rethrows what the executor threw. Forgets the job on the
/// executor at the end.
bool run_evaluation_batches(const std::string& id, const EvaluationWork& work, Executor& executor, size_t batch,
                            std::map<int, RolloutOutcome>& done,
                            const std::function<void(const std::vector<RolloutOutcome>&)>& batch_done,
                            const std::atomic<bool>* abandon = nullptr);

/// Rollout `index` of the plan with what `outcome` measured.
EvalRollout eval_rollout(const EvalPlan& plan, const EvaluationWork& work, int index, const RolloutOutcome& outcome);
/// Every rollout of the plan in plan order; `outcomes` must hold all of them.
std::vector<EvalRollout> eval_rollouts(const EvalPlan& plan, const EvaluationWork& work,
                                       const std::map<int, RolloutOutcome>& outcomes);

/// `locomod eval`: runs every rollout of the plan on `executor` and returns them in plan order.
std::vector<EvalRollout> run_evaluation(const EvalPlan& plan, Executor& executor, const EvalProgress& progress = {},
                                        size_t batch = kEvalBatch);

}  // namespace locomod
