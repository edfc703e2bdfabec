// The job an executor runs rollouts of, whatever it is: a training job or an evaluation. Both
// travel to workers as one self-contained JSON document and become a RolloutContext there.
#pragma once

#include <memory>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.h"
#include "server/execution/rollout_task.h"

namespace locomod {

struct TrainingJob;
struct EvaluationWork;

/// Everything fixed for the rollouts of one job (robot, scenes, plugins, frozen weights), built
/// once per job and worker, then shared read-only by its threads.
class RolloutContext {
 public:
  virtual ~RolloutContext() = default;
  /// Runs one rollout; a physics blow-up comes back as a failed outcome, never an exception.
  virtual RolloutOutcome run(const RolloutTask& task) const = 0;
};

/// A training job or an evaluation, by reference (it owns nothing): what Executor::run takes.
/// Implicit from either, so a call site passes its job as it is.
class RolloutJob {
 public:
  RolloutJob(const TrainingJob& job) : training_(&job) {}      // NOLINT(google-explicit-constructor)
  RolloutJob(const EvaluationWork& work) : evaluation_(&work) {}  // NOLINT(google-explicit-constructor)

  /// The self-contained form a worker builds the context from (rollout_context_from_json).
  nlohmann::json to_json() const;
  /// Builds the job's context; throws when it cannot (a plugin missing, a bad scene).
  std::shared_ptr<const RolloutContext> context(std::shared_ptr<const PluginRegistry> plugins) const;
  /// The training job, or nullptr for an evaluation.
  const TrainingJob* training() const { return training_; }

 private:
  const TrainingJob* training_ = nullptr;
  const EvaluationWork* evaluation_ = nullptr;
};

/// The context of a job given in RolloutJob::to_json's form: an evaluation when it carries
/// "format": "locomod.eval-work", else a training job.
std::shared_ptr<const RolloutContext> rollout_context_from_json(const nlohmann::json& j,
                                                                std::shared_ptr<const PluginRegistry> plugins);

}  // namespace locomod
