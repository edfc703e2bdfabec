// The state of one PI^BB training job between iterations: the learner, and the best weights
// seen so far. The loop that drives it (training_loop.h) is shared by `locomod train` and the
// job server.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/pibb.h"
#include "core/weight_set.h"
#include "server/execution/iteration_record.h"
#include "server/execution/rollout_task.h"
#include "server/execution/training_job.h"

namespace locomod {

/// A training job in progress: ask for an iteration's tasks, tell their outcomes.
class TrainingRun {
 public:
  TrainingRun(std::string job_id, TrainingJob job);
  /// Continues from state() of an earlier run of the same job.
  static TrainingRun resume(std::string job_id, TrainingJob job, const nlohmann::json& state);

  bool finished() const { return pibb_.iteration() >= job_.iterations; }
  int iteration() const { return pibb_.iteration(); }
  double sigma() const { return pibb_.sigma(); }
  const TrainingJob& job() const { return job_; }
  const std::string& id() const { return id_; }

  /// The K rollouts of the current iteration (the same ones until complete() is called).
  std::vector<RolloutTask> tasks();
  /// Updates the learner with the outcomes of tasks(); failed rollouts count as the worst.
  IterationRecord complete(std::vector<RolloutOutcome> outcomes);

  /// Everything needed to continue bit-identically: learner state and best weights so far.
  nlohmann::json state() const;

  WeightSet latest() const;     // the learner's current parameters
  WeightSet best_mean() const;  // the iteration with the fewest failed rollouts, then the best mean reward
  WeightSet best_max() const;   // the single best rollout's weights
  /// The mean candidate of the iteration that did best on the held-out seeds (most rollouts at
  /// the scene's goal, then the fewest failed, then the best mean reward; the reward recorded is
  /// that held-out mean), once an iteration was scored there.
  std::optional<WeightSet> best_holdout() const;
  bool has_holdout() const { return !job_.holdout.seeds.empty(); }

 private:
  WeightSet weight_set(const std::vector<double>& w, int iteration, double reward) const;

  std::string id_;
  TrainingJob job_;
  Pibb pibb_;
  std::vector<std::vector<double>> pending_;  // candidates of the current iteration
  struct Best {
    std::vector<double> weights;
    int iteration = -1;
    double reward = 0;
    int failures = 0;  // failed rollouts of that iteration (best_mean prefers fewer)
    int successes = 0;  // held-out rollouts at the goal (best_holdout prefers more)
  } best_mean_, best_max_, best_holdout_;
  double last_mean_ = 0;  // mean reward of the last finished iteration
};

/// The run's progress as the job store commits it after an iteration.
RunProgress run_progress(const TrainingRun& run);

}  // namespace locomod
