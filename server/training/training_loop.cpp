#include "server/training/training_loop.h"

namespace locomod {

bool run_training(TrainingRun& run, Executor& executor, TrainingObserver& observer, const std::atomic<bool>* cancel) {
  while (!run.finished()) {
    if (cancel && cancel->load()) return false;
    const std::vector<RolloutTask> tasks = run.tasks();
    std::vector<RolloutOutcome> outcomes = executor.run(run.id(), run.job(), tasks, cancel);
    // An abandoned iteration is discarded whole: the learner never sees a partial one.
    if (cancel && cancel->load()) return false;
    const IterationRecord record = run.complete(std::move(outcomes));
    observer.iteration_done(run, record);
  }
  executor.forget(run.id());
  return true;
}

}  // namespace locomod
