#include "server/execution/rollout_service.h"

#include "core/plugin_reward.h"

namespace locomod {

const RewardBreakdown* ScoredRollout::reward_of(const std::string& name) const {
  for (const auto& [behaviour, reward] : rewards)
    if (behaviour == name) return &reward;
  return nullptr;
}

ScoredRollout run_scored_rollout(const AssembledController& prototype, const sim::RobotModel& robot,
                                 const sim::Scene& scene, sim::RolloutOptions options) {
  options.events.insert(options.events.begin(), prototype.events.begin(), prototype.events.end());
  Controller controller = prototype.controller;
  const sim::RolloutResult r = sim::run_rollout(robot, scene, controller, options);
  ScoredRollout out{r.metrics, r.failure, {}};
  if (!r.failure.empty()) return out;
  const RobotView view(robot.layout);
  for (const ScoredBehaviour& b : prototype.behaviours)
    out.rewards.emplace_back(b.name, evaluate_reward(*b.behaviour, r.metrics, b.params, view));
  return out;
}

nlohmann::json rewards_json(const ScoredRollout& rollout) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, reward] : rollout.rewards) {
    nlohmann::json terms = nlohmann::json::object();
    for (const auto& [term, value] : reward.terms) terms[term] = value;
    out[name] = {{"total", reward.total}, {"terms", terms}};
  }
  return out;
}

}  // namespace locomod
