// The one path every command takes to a rollout: an assembled controller run in a scene, then
// scored by each of its behaviours. `rollout`, `eval`, training and the Redis workers all call it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.h"
#include "sim/controller_assembly.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"
#include "sim/scene.h"

namespace locomod {

/// What one rollout measured and how each behaviour of its controller scored it.
struct ScoredRollout {
  RolloutMetrics metrics{};
  std::string failure;  // empty unless the physics blew up or the robot fell off
  /// Per behaviour, the base first, then the modules in order; empty when the rollout failed,
  /// whose metrics mean nothing.
  std::vector<std::pair<std::string, RewardBreakdown>> rewards;

  /// The reward of behaviour `name`, or nullptr (a failed rollout has none).
  const RewardBreakdown* reward_of(const std::string& name) const;
};

/// Runs a copy of `prototype` (so the prototype serves any number of rollouts, on any thread)
/// on `robot` in `scene`: the controller's schedule events first, then options.events
/// (removals), in one list. A physics blow-up is a failed rollout, not an exception; throws
/// std::invalid_argument for an event naming a module the controller does not have.
ScoredRollout run_scored_rollout(const AssembledController& prototype, const sim::RobotModel& robot,
                                 const sim::Scene& scene, sim::RolloutOptions options);

/// {"<behaviour>": {"total": r, "terms": {"<term>": t, ...}}, ...}: for `rollout --json` and
/// evaluation reports.
nlohmann::json rewards_json(const ScoredRollout& rollout);

}  // namespace locomod
