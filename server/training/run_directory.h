// The files of one training run on disk, as `locomod train` writes them.
#pragma once

#include <fstream>
#include <string>

#include "server/training/training_loop.h"

namespace locomod {

/// Writes a run's folder as it goes: job.json (the resolved job), log.csv (one row per
/// iteration: sigma, mean/max/min reward and of each named term, and for a job with held-out
/// seeds the held-out mean, failures and successes), latest.json, best_mean.json, best_max.json,
/// best_holdout.json (once an iteration was scored on held-out seeds) and state.json (to
/// continue the run), each weight file replaced atomically.
class RunDirectory : public TrainingObserver {
 public:
  /// Creates the folder (and parents). An existing log.csv there is replaced, or with
  /// `continue_after` > 0 (a run resumed from its state.json) cut to that many iterations and
  /// continued.
  RunDirectory(std::string folder, const TrainingJob& job, int continue_after = 0);
  void iteration_done(const TrainingRun& run, const IterationRecord& record) override;
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
  std::ofstream log_;
  bool header_written_ = false;
};

}  // namespace locomod
