#include "server/training_loop.h"

namespace locomod {

bool run_training(TrainingRun& run, Executor& executor, TrainingObserver& observer, const std::atomic<bool>* cancel) {
  while (!run.finished()) {
    if (cancel && cancel->load()) return false;
    const std::vector<RolloutTask> tasks = run.tasks();
    const IterationRecord record = run.complete(executor.run(run.id(), run.job(), tasks));
    observer.iteration_done(run, record);
  }
  executor.forget(run.id());
  return true;
}

}  // namespace locomod
