// The training loop: the one piece of code that `locomod train` and the job server both run.
#pragma once

#include <atomic>

#include "server/execution/executor.h"
#include "server/training/training_run.h"

namespace locomod {

/// Told about every finished iteration: writes files, commits to a database, prints progress.
class TrainingObserver {
 public:
  virtual ~TrainingObserver() = default;
  /// Called after the learner was updated; run.state() already includes this iteration.
  virtual void iteration_done(const TrainingRun& run, const IterationRecord& record) = 0;
};

/// Runs iterations until the job finishes or `cancel` becomes true (the executor then abandons
/// the iteration in progress, which is not told to the learner). Returns true when the job
/// finished.
bool run_training(TrainingRun& run, Executor& executor, TrainingObserver& observer,
                  const std::atomic<bool>* cancel = nullptr);

}  // namespace locomod
