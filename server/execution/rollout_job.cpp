#include "server/execution/rollout_job.h"

#include "server/execution/evaluation_work.h"
#include "server/execution/training_context.h"
#include "server/execution/training_job.h"

namespace locomod {

nlohmann::json RolloutJob::to_json() const {
  return training_ ? locomod::to_json(*training_) : locomod::to_json(*evaluation_);
}

std::shared_ptr<const RolloutContext> RolloutJob::context(std::shared_ptr<const PluginRegistry> plugins) const {
  if (training_) return std::make_shared<const TrainingContext>(*training_, std::move(plugins));
  return std::make_shared<const EvaluationContext>(*evaluation_, std::move(plugins));
}

std::shared_ptr<const RolloutContext> rollout_context_from_json(const nlohmann::json& j,
                                                                std::shared_ptr<const PluginRegistry> plugins) {
  if (is_evaluation_work(j)) return RolloutJob(evaluation_work_from_json(j)).context(std::move(plugins));
  return RolloutJob(training_job_from_json(j, *plugins)).context(std::move(plugins));
}

}  // namespace locomod
