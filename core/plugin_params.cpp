#include "core/plugin_params.h"

#include <cmath>
#include <stdexcept>

namespace locomod {

namespace {

std::string param_names(const LocomodPlugin& plugin) {
  std::string names;
  for (uint32_t i = 0; i < plugin.param_count; ++i) {
    if (!names.empty()) names += ", ";
    names += plugin.params[i].name;
  }
  return names.empty() ? "none" : names;
}

}  // namespace

std::vector<double> resolve_params(const LocomodPlugin& plugin, const nlohmann::json& overrides,
                                   const std::string& origin) {
  std::vector<double> values;
  for (uint32_t i = 0; i < plugin.param_count; ++i) values.push_back(plugin.params[i].value);
  if (overrides.is_null()) return values;
  if (!overrides.is_object()) {
    throw std::invalid_argument(origin + ": must be an object of parameter values for plugin '" +
                                plugin.name + "'");
  }
  for (const auto& [key, value] : overrides.items()) {
    uint32_t index = 0;
    while (index < plugin.param_count && key != plugin.params[index].name) ++index;
    const std::string field = origin + "." + key;
    if (index == plugin.param_count) {
      throw std::invalid_argument(field + ": unknown parameter of plugin '" + plugin.name +
                                  "' (known: " + param_names(plugin) + ")");
    }
    if (!value.is_number()) throw std::invalid_argument(field + ": must be a number");
    const double number = value.get<double>();
    if (!std::isfinite(number) || std::abs(number) > kMaxParamMagnitude)
      throw std::invalid_argument(field + ": must be a number in [-1e6, 1e6]");
    values[index] = number;
  }
  return values;
}

std::vector<double> learned_params(const LocomodPlugin& plugin, const WeightSet& weights, const std::string& origin) {
  return resolve_params(plugin, nlohmann::json(weights.params), origin + ": params");
}

nlohmann::json param_defaults(const LocomodPlugin& plugin) {
  nlohmann::json defaults = nlohmann::json::object();
  for (uint32_t i = 0; i < plugin.param_count; ++i) {
    defaults[plugin.params[i].name] = plugin.params[i].value;
  }
  return defaults;
}

}  // namespace locomod
