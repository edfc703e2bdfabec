#include "core/plugin_reward.h"

#include <stdexcept>
#include <string>

namespace locomod {

RewardBreakdown evaluate_reward(const LocomodPlugin& plugin, const RolloutMetrics& metrics,
                                const std::vector<double>& params, const RobotView& robot) {
  if (params.size() != plugin.param_count) {
    throw std::invalid_argument(std::string("plugin '") + plugin.name + "': reward got " +
                                std::to_string(params.size()) + " parameters, it declares " +
                                std::to_string(plugin.param_count));
  }
  // Terms the plugin forgets to write read as 0, not as garbage.
  std::vector<double> terms(plugin.reward_term_count, 0.0);
  RewardBreakdown breakdown;
  breakdown.total = plugin.reward(&metrics, params.data(), robot.get(), terms.data());
  for (uint32_t i = 0; i < plugin.reward_term_count; ++i) {
    breakdown.terms.emplace_back(plugin.reward_terms[i], terms[i]);
  }
  return breakdown;
}

}  // namespace locomod
