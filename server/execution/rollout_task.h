// One PI^BB rollout as a unit of work: what to run, what came out, and how a worker runs it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.h"
#include "server/execution/training_job.h"

namespace locomod {

/// Rollout k of an iteration of a job: the candidate weights and the seed of the world.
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

/// Everything fixed for the rollouts of one job (robot, scene, plugins, frozen weights),
/// built once per job and worker, then shared read-only by its threads. A rollout is the
/// job's controller (frozen base and modules plus the candidate set) assembled, run and
/// scored by the rollout service, as `rollout` and `eval` run theirs.
class RolloutContext {
 public:
  RolloutContext(TrainingJob job, std::shared_ptr<const PluginRegistry> plugins);
  ~RolloutContext();
  /// Runs one rollout; a physics blow-up comes back as a failed outcome, never an exception.
  RolloutOutcome run(const RolloutTask& task) const;
  const TrainingJob& job() const { return job_; }

 private:
  struct World;
  TrainingJob job_;
  std::shared_ptr<const PluginRegistry> plugins_;
  std::unique_ptr<const World> world_;
};

}  // namespace locomod
