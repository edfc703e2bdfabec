// Where rollouts run: threads of this process (LocalPool) or workers behind Redis.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "server/execution/rollout_job.h"

namespace locomod {

/// Runs the rollout tasks of one iteration of a training job, or of one batch of an evaluation.
/// Several jobs may call run() at once from their own threads; an executor shares its workers
/// between them.
class Executor {
 public:
  virtual ~Executor() = default;
  /// Runs every task (all of one job); returns the outcomes in task order. Blocks. Once
  /// `abandon` (may be null) turns true, tasks not yet started are dropped and run() returns
  /// early with fewer outcomes: a cancel then waits for at most the rollouts in flight.
  virtual std::vector<RolloutOutcome> run(const std::string& job_id, const RolloutJob& job,
                                          const std::vector<RolloutTask>& tasks,
                                          const std::atomic<bool>* abandon) = 0;
  /// The job is over: drop what was cached for it.
  virtual void forget(const std::string& job_id) = 0;
  /// Worker threads or processes currently serving, for progress estimates.
  virtual int workers() const = 0;
};

}  // namespace locomod
