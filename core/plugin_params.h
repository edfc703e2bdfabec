// A plugin's parameter values: its declared defaults with a job file's overrides applied.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_api.h"
#include "core/weight_set.h"

namespace locomod {

/// The largest magnitude a parameter may take. The shipped ones stay below 1e3; a reward weight
/// near 1e308 overflows the reward, so PI^BB's update turns every weight into NaN.
inline constexpr double kMaxParamMagnitude = 1e6;

/// The defaults of `plugin` in declaration order, with `overrides` (a JSON object
/// {"name": number, ...}, or null for none) applied. Throws std::invalid_argument naming
/// `origin` (e.g. "job.json: params") and the field for a non-object, an unknown name, a
/// non-number, or a value that is not finite or beyond kMaxParamMagnitude.
std::vector<double> resolve_params(const LocomodPlugin& plugin, const nlohmann::json& overrides,
                                   const std::string& origin);

/// What a module learned as `weights` runs with: the defaults of `plugin` with the params the
/// set records applied. Throws std::invalid_argument naming `origin` (the weight file) and the
/// field for a parameter the plugin does not have.
std::vector<double> learned_params(const LocomodPlugin& plugin, const WeightSet& weights, const std::string& origin);

/// The defaults of `plugin` as a JSON object {"name": value, ...}.
nlohmann::json param_defaults(const LocomodPlugin& plugin);

}  // namespace locomod
