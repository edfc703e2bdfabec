#include "core/plugin_reward.h"

#include <map>
#include <stdexcept>

#include "core/expression.h"
#include "core/metrics_json.h"
#include "core/plugin_params.h"

namespace locomod {

namespace {

// The names a formula reads, and the common quantities worked out on first use.
class RewardScope {
 public:
  RewardScope(const Behaviour& b, const RolloutMetrics& m, const std::vector<double>& params, const LocomodRobot& r)
      : behaviour_(b), params_(params) {
    for (const auto& [name, value] : metric_values(m)) names_[name] = value;
    names_["robot_walk_height_m"] = r.walk_height_m;
    names_["robot_width_m"] = r.width_m;
    names_["robot_height_m"] = r.height_m;
    names_["robot_leg_length_m"] = r.leg_length_m;
  }

  const double* lookup(const std::string& name) {
    if (const int i = behaviour_.param_index(name); i >= 0) return &params_[i];
    if (const auto it = names_.find(name); it != names_.end()) return &it->second;
    for (const auto& [quantity, formula] : common_reward_quantities()) {
      if (quantity != name) continue;
      try {
        return &(names_[name] = evaluate(formula));
      } catch (const ExpressionError& e) {
        throw ExpressionError("the common quantity " + name + " = " + formula + ": " + e.what());
      }
    }
    return nullptr;
  }

  double evaluate(const std::string& formula) {
    return evaluate_formula(formula, [this](const std::string& name) { return lookup(name); });
  }

  bool is_metric_or_robot(const std::string& name) const { return names_.count(name) > 0; }

 private:
  const Behaviour& behaviour_;
  const std::vector<double>& params_;
  std::map<std::string, double> names_;
};

double term_value(const Behaviour& b, const RewardTerm& term, RewardScope& scope, const RolloutMetrics& m,
                  const ParamView& params, const RobotView& robot) {
  if (!term.code) return scope.evaluate(term.formula);
  return b.code->abi().reward_term(term.name.c_str(), &m, params.get(), robot.get());
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& common_reward_quantities() {
  // Each sub-term in radians, as the original's weights were tuned; the paper caps gamma at 8.
  static const std::vector<std::pair<std::string, std::string>> quantities = {
      {"instability",
       "min(w_stability * (stability_height_std * height_std_m + stability_heading * rad(heading_abs_mean_deg) + "
       "stability_roll * rad(roll_abs_mean_deg) + stability_pitch * rad(pitch_abs_mean_deg)), stability_max)"},
      {"height_error", "max(0, 1 - height_mean_m / (desired_height * robot_walk_height_m))"},
  };
  return quantities;
}

RewardBreakdown evaluate_reward(const Behaviour& behaviour, const RolloutMetrics& metrics,
                                const std::vector<double>& params, const RobotView& robot) {
  const ParamView view(behaviour, params);
  RewardScope scope(behaviour, metrics, params, *robot.get());
  RewardBreakdown breakdown;
  for (const RewardTerm& term : behaviour.reward) {
    const double value = term_value(behaviour, term, scope, metrics, view, robot);
    breakdown.terms.emplace_back(term.name, value);
    breakdown.total += value;
  }
  return breakdown;
}

std::vector<std::string> reward_problems(const Behaviour& behaviour, const RobotView& robot) {
  std::vector<std::string> problems;
  std::vector<double> defaults;
  for (const BehaviourParam& p : behaviour.params) defaults.push_back(p.value);
  const RolloutMetrics metrics{};
  const ParamView view(behaviour, defaults);
  RewardScope scope(behaviour, metrics, defaults, *robot.get());
  for (const BehaviourParam& p : behaviour.params) {
    bool shadows = scope.is_metric_or_robot(p.name);
    for (const auto& quantity : common_reward_quantities()) shadows = shadows || quantity.first == p.name;
    if (shadows) problems.push_back("parameters: '" + p.name + "' is the name of a metric or quantity the reward reads");
  }
  for (size_t i = 0; i < behaviour.reward.size(); ++i) {
    const RewardTerm& term = behaviour.reward[i];
    const std::string where = "reward[" + std::to_string(i) + "] (" + term.name + ")";
    if (term.code && (!behaviour.code || !behaviour.code->abi().reward_term)) {
      problems.push_back(where + ": marked code, but the behaviour's library has no reward_term");
      continue;
    }
    try {
      term_value(behaviour, term, scope, metrics, view, robot);
    } catch (const ExpressionError& e) {
      problems.push_back(where + ".formula: " + e.what());
    }
  }
  for (const std::string& name : view.unknown())
    problems.push_back("reward: the library's reward_term reads parameter '" + name + "', which the manifest does not declare");
  return problems;
}

}  // namespace locomod
