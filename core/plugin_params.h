// A behaviour's parameter values: its manifest's defaults with a job file's overrides applied,
// and how plugin code reads them by name.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/behaviour.h"
#include "core/plugin_api.h"
#include "core/weight_set.h"

namespace locomod {

/// The largest magnitude a parameter may take. The shipped ones stay below 1e3; a reward weight
/// near 1e308 overflows the reward, so PI^BB's update turns every weight into NaN.
inline constexpr double kMaxParamMagnitude = 1e6;

/// The defaults of `behaviour` in declaration order, with `overrides` (a JSON object
/// {"name": number, ...}, or null for none) applied. Throws std::invalid_argument naming
/// `origin` (e.g. "job.json: params") and the field for a non-object, an unknown name, a
/// non-number, or a value that is not finite or beyond kMaxParamMagnitude.
std::vector<double> resolve_params(const Behaviour& behaviour, const nlohmann::json& overrides,
                                   const std::string& origin);

/// What a module learned as `weights` runs with: the defaults of `behaviour` with the params
/// the set records applied. Throws std::invalid_argument naming `origin` (the weight file) and
/// the field for a parameter the behaviour does not have.
std::vector<double> learned_params(const Behaviour& behaviour, const WeightSet& weights, const std::string& origin);

/// The defaults of `behaviour` as a JSON object {"name": value, ...}.
nlohmann::json param_defaults(const Behaviour& behaviour);

/// The ABI's view of one set of values (LocomodParams), for plugin code that reads parameters by
/// name. A name the behaviour does not declare reads as NaN and is remembered in unknown().
/// Not copyable: the view points into itself.
class ParamView {
 public:
  ParamView(const Behaviour& behaviour, const std::vector<double>& values);
  ParamView(const ParamView&) = delete;
  ParamView& operator=(const ParamView&) = delete;
  const LocomodParams* get() const { return &abi_; }
  /// The undeclared names the code asked for, in order of first asking.
  const std::vector<std::string>& unknown() const { return unknown_; }

 private:
  static double value(const LocomodParams* params, const char* name);

  LocomodParams abi_;
  const Behaviour& behaviour_;
  const std::vector<double>& values_;
  mutable std::vector<std::string> unknown_;
};

}  // namespace locomod
