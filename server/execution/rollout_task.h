// One rollout as a unit of work: what to run and what came out (a training rollout of PI^BB, or
// one rollout of an evaluation plan).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.h"
#include "server/execution/training_job.h"

namespace locomod {

/// Rollout k of an iteration of a job: the candidate weights and the seed of the world. For an
/// evaluation, the iteration is a batch, k the rollout's index in plan order, weights empty.
struct RolloutTask {
  std::string job_id;
  int iteration = 0;
  int k = 0;
  std::vector<double> weights;  // the 60 candidate weights of the learned set
  uint64_t seed = 0;
};

/// What one rollout gave: its reward with named terms, its metrics, and why it failed if it did.
struct RolloutOutcome {
  int iteration = 0;
  int k = 0;
  RewardBreakdown reward;
  RolloutMetrics metrics{};
  std::string failure;  // empty when the physics stayed sane
  /// An evaluation's: every behaviour's reward and terms (rewards_json), and the recording of a
  /// rollout its plan records; null for training rollouts, which are scored by one behaviour.
  nlohmann::json rewards, recording;
};

nlohmann::json to_json(const RolloutTask& t);
RolloutTask rollout_task_from_json(const nlohmann::json& j);
nlohmann::json to_json(const RolloutOutcome& o);
RolloutOutcome rollout_outcome_from_json(const nlohmann::json& j);

/// The seed of rollout k of an iteration: a pure function of (job seed, iteration, k), so a
/// result does not depend on which worker ran it or how often.
uint64_t rollout_seed(uint64_t job_seed, int iteration, int k);

/// The scene parameters of one rollout: the job's fixed scene_params, and each of its
/// scene_ranges drawn from the rollout's seed (the same draw on every machine).
std::map<std::string, double> rollout_scene_params(const TrainingJob& job, uint64_t rollout_seed);

}  // namespace locomod
