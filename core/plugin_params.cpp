#include "core/plugin_params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace locomod {

namespace {

std::string param_names(const Behaviour& behaviour) {
  std::string names;
  for (const BehaviourParam& p : behaviour.params) names += (names.empty() ? "" : ", ") + p.name;
  return names.empty() ? "none" : names;
}

}  // namespace

std::vector<double> resolve_params(const Behaviour& behaviour, const nlohmann::json& overrides,
                                   const std::string& origin) {
  std::vector<double> values;
  for (const BehaviourParam& p : behaviour.params) values.push_back(p.value);
  if (overrides.is_null()) return values;
  if (!overrides.is_object()) {
    throw std::invalid_argument(origin + ": must be an object of parameter values for behaviour '" +
                                behaviour.name + "'");
  }
  for (const auto& [key, value] : overrides.items()) {
    const int index = behaviour.param_index(key);
    const std::string field = origin + "." + key;
    if (index < 0) {
      throw std::invalid_argument(field + ": unknown parameter of behaviour '" + behaviour.name +
                                  "' (known: " + param_names(behaviour) + ")");
    }
    if (!value.is_number()) throw std::invalid_argument(field + ": must be a number");
    const double number = value.get<double>();
    if (!std::isfinite(number) || std::abs(number) > kMaxParamMagnitude)
      throw std::invalid_argument(field + ": must be a number in [-1e6, 1e6]");
    values[index] = number;
  }
  return values;
}

std::vector<double> learned_params(const Behaviour& behaviour, const WeightSet& weights, const std::string& origin) {
  return resolve_params(behaviour, nlohmann::json(weights.params), origin + ": params");
}

nlohmann::json param_defaults(const Behaviour& behaviour) {
  nlohmann::json defaults = nlohmann::json::object();
  for (const BehaviourParam& p : behaviour.params) defaults[p.name] = p.value;
  return defaults;
}

ParamView::ParamView(const Behaviour& behaviour, const std::vector<double>& values)
    : abi_{this, &ParamView::value}, behaviour_(behaviour), values_(values) {
  if (values.size() != behaviour.params.size())
    throw std::invalid_argument("behaviour '" + behaviour.name + "': got " + std::to_string(values.size()) +
                                " parameter values, it declares " + std::to_string(behaviour.params.size()));
}

double ParamView::value(const LocomodParams* params, const char* name) {
  const auto* view = static_cast<const ParamView*>(params->host);
  const std::string key = name ? name : "";
  const int index = view->behaviour_.param_index(key);
  if (index >= 0) return view->values_[index];
  if (std::find(view->unknown_.begin(), view->unknown_.end(), key) == view->unknown_.end())
    view->unknown_.push_back(key);
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace locomod
