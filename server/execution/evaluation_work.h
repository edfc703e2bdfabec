// An evaluation's rollouts as a unit of work: each controller x case of a plan with its weights
// inline, so that a worker on another host runs them without the plan's files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/controller_assembly.h"
#include "server/execution/rollout_job.h"
#include "sim/rollout_randomisation.h"

namespace locomod {

namespace sim {
struct RobotModel;
}

/// One controller in one case: the controller with the case's "without" modules already taken
/// out, the modules it loses mid-run, the scene at every sweep point, and the seeds.
struct EvaluationSetup {
  ControllerSpec controller;
  std::map<std::string, double> remove_at;  // module -> time (s): a sensor fault
  std::string scene;
  std::vector<std::map<std::string, double>> points;  // scene parameters per sweep point
  double seconds = 6;
  bool stop_at_goal = false;
  std::vector<uint64_t> seeds;
  std::vector<uint64_t> record;  // seeds whose rollouts come back with their recording
  sim::RolloutRandomisation randomise;
};

/// Which rollout: a setup, one of its sweep points and one of its seeds.
struct EvaluationRolloutIndex {
  size_t setup = 0, point = 0;
  uint64_t seed = 0;
};

/// Every setup of an evaluation, on one robot. Rollout k (a task's k) is rollouts()[k].
struct EvaluationWork {
  std::string robot;
  std::vector<EvaluationSetup> setups;

  /// Setups in order, each one's points in order, each point's seeds in order.
  std::vector<EvaluationRolloutIndex> rollouts() const;
};

/// Whether `j` is to_json(EvaluationWork) rather than a training job ("format": "locomod.eval-work").
bool is_evaluation_work(const nlohmann::json& j);
nlohmann::json to_json(const EvaluationWork& work);
/// Throws std::runtime_error naming the field that is missing or malformed.
EvaluationWork evaluation_work_from_json(const nlohmann::json& j);

/// An evaluation's rollout context: each setup's controller assembled and its scenes loaded once.
/// A rollout's result depends only on its setup, point and seed.
class EvaluationContext : public RolloutContext {
 public:
  /// Throws when a controller cannot be assembled (plugin missing, weights that do not fit the
  /// robot) or a scene not loaded, naming the file.
  EvaluationContext(EvaluationWork work, std::shared_ptr<const PluginRegistry> plugins);
  ~EvaluationContext() override;
  /// Runs rollout task.k; a rollout that throws is a failed outcome (metrics.failed = 1).
  RolloutOutcome run(const RolloutTask& task) const override;

 private:
  struct Setup;
  EvaluationWork work_;
  const sim::RobotModel* robot_;
  std::vector<EvaluationRolloutIndex> rollouts_;
  std::vector<Setup> setups_;
};

}  // namespace locomod
