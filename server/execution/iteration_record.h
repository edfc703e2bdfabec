// One finished training iteration and where the run stood after it: what the training loop
// hands its observers and what the job store commits, without the learner itself.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/execution/rollout_task.h"

namespace locomod {

/// How an iteration's mean candidate did on the job's held-out seeds. Failed rollouts rank with
/// the worst sane one, as in training.
struct HoldoutScore {
  double mean = 0;    // of the total rewards
  int rollouts = 0;
  int failures = 0;   // rollouts that blew up or fell off the scene
  int successes = 0;  // rollouts that reached the scene's goal without falling
};

/// One finished iteration, as logged and committed.
struct IterationRecord {
  int iteration = 0;
  double sigma = 0;                      // exploration noise the rollouts used
  std::vector<RolloutOutcome> outcomes;  // in rollout order
  double mean = 0, max = 0, min = 0;     // of the total rewards
  std::vector<std::string> term_names;
  std::vector<double> term_mean, term_max, term_min;
  int failures = 0;                      // rollouts that blew up or fell off the scene
  std::vector<double> theta;             // the learner's parameters after the update
  std::optional<HoldoutScore> holdout;   // when this iteration was scored on the held-out seeds
};

/// A training run just after an iteration: what the job row records besides the iteration.
struct RunProgress {
  std::string job_id;
  int iteration = 0;    // finished iterations
  double sigma = 0;     // noise of the next iteration
  double best_mean_reward = 0, best_max_reward = 0;
  nlohmann::json state;  // everything needed to continue (TrainingRun::state())
};

}  // namespace locomod
