// Calling a plugin's reward on the metrics of one rollout.
#pragma once

#include <vector>

#include "core/plugin_api.h"
#include "core/robot_layout.h"
#include "core/types.h"

namespace locomod {

/// The plugin's reward of one rollout of `robot` with its named terms. `params` are the values
/// from resolve_params(); throws std::invalid_argument if their count does not match the plugin.
RewardBreakdown evaluate_reward(const LocomodPlugin& plugin, const RolloutMetrics& metrics,
                                const std::vector<double>& params, const RobotView& robot);

}  // namespace locomod
