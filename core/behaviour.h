// A behaviour plugin as the host uses it: the data of its manifest and, where it has code, the
// callbacks of its library.
#pragma once

#include <string>
#include <vector>

#include "core/plugin_code.h"

namespace locomod {

/// A named number with a default and a one-line doc: a reward weight or a filter constant.
struct BehaviourParam {
  std::string name;
  double value = 0.0;
  std::string doc;
};

/// One named term of a reward: its signed contribution, a formula over the behaviour's
/// parameters, the rollout's metrics, the robot's sizes and the common quantities, or computed
/// by the library's reward_term when `code` is set.
struct RewardTerm {
  std::string name;
  std::string formula;  // empty when code
  bool code = false;
  std::string doc;
};

/// Where a module's signal comes from: nowhere (the base), its activation command on every leg
/// (advanced modules), or the library's filter.
enum class FilterSource { None, Activation, Code };

/// One behaviour: what trains it, what it inhibits, its parameters, reward terms and filter.
/// `code` points into a library the registry keeps open, or is nullptr for a behaviour that is
/// data only.
struct Behaviour {
  std::string name;
  /// Other names of it, as weight files from elsewhere give them (the original
  /// implementation's RL_job_tilt.json is our posture); the registry finds it by them too.
  std::vector<std::string> aliases;
  std::string kind;  // "base" | "primitive" | "advanced"
  std::string description;  // one sentence
  std::string notes;        // why it is built as it is: sources, choices, measurements
  /// Training scene: a path when the behaviour's folder holds it, else a name under
  /// environments/ (as the manifest writes it).
  std::string scene;
  /// Evaluation plans the manifest names, as paths (its folder first, then the tree).
  std::vector<std::string> plans;
  double rollout_seconds = 0.0;
  double noise_sigma = 0.0;  // PI^BB's initial exploration noise
  std::vector<std::string> inhibits;  // modules silenced while this one is active
  /// What its filter reads on a robot (of behaviour_sensors()): a deployed runtime disables the
  /// module when one of them goes silent.
  std::vector<std::string> sensors;
  std::vector<BehaviourParam> params;
  std::vector<RewardTerm> reward;
  FilterSource filter = FilterSource::None;
  const PluginCode* code = nullptr;
  std::string manifest_file;
  std::string library_file;  // empty without code

  bool is_base() const { return kind == "base"; }
  /// Index of the parameter called `name` in params, or -1.
  int param_index(const std::string& name) const;
};

/// The sensors a behaviour may name: the IMU (attitude, heading) and the head's range sensor.
inline const std::vector<std::string>& behaviour_sensors() {
  static const std::vector<std::string> names = {"imu", "range"};
  return names;
}

}  // namespace locomod
