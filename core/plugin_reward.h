// A behaviour's reward of one rollout: its named terms, each a formula or plugin code.
#pragma once

#include <string>
#include <vector>

#include "core/behaviour.h"
#include "core/robot_layout.h"
#include "core/types.h"

namespace locomod {

/// The quantities every behaviour may use in its formulas, each itself a formula over
/// parameters the behaviour must then declare: "instability" (the paper's gamma) and
/// "height_error" (its xi). Name and formula, for docs and `locomod plugins`.
const std::vector<std::pair<std::string, std::string>>& common_reward_quantities();

/// The reward of one rollout of `robot` with its named terms, in the manifest's order; the total
/// is their sum. `params` are the values from resolve_params(); throws std::invalid_argument if
/// their count does not match the behaviour. A formula reads the behaviour's parameters, the
/// metrics (by their JSON names), robot_walk_height_m, robot_width_m, robot_height_m,
/// robot_leg_length_m and the common quantities.
RewardBreakdown evaluate_reward(const Behaviour& behaviour, const RolloutMetrics& metrics,
                                const std::vector<double>& params, const RobotView& robot);

/// What is wrong with the reward of `behaviour`, one line per problem naming the term: a formula
/// that does not parse or reads an unknown name, a parameter named like a metric, a code term
/// without a library, or code that reads an undeclared parameter. Empty when it is usable.
std::vector<std::string> reward_problems(const Behaviour& behaviour, const RobotView& robot);

}  // namespace locomod
