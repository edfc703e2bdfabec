// How a worker runs the rollouts of a training job.
#pragma once

#include <memory>

#include "server/execution/rollout_job.h"
#include "server/execution/training_job.h"

namespace locomod {

/// A training job's rollout context: its robot, scene and frozen weights. A rollout is the
/// job's controller (frozen base and modules plus the candidate set) assembled, run and scored
/// by the rollout service, as `rollout` and `eval` run theirs.
class TrainingContext : public RolloutContext {
 public:
  TrainingContext(TrainingJob job, std::shared_ptr<const PluginRegistry> plugins);
  ~TrainingContext() override;
  RolloutOutcome run(const RolloutTask& task) const override;
  const TrainingJob& job() const { return job_; }

 private:
  struct World;
  TrainingJob job_;
  std::shared_ptr<const PluginRegistry> plugins_;
  std::unique_ptr<const World> world_;
};

}  // namespace locomod
