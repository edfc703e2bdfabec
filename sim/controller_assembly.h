// Building the Controller of a rollout from files: a controller file or a single weight set,
// plus extra module weight sets, each module driven by the plugin of its behaviour.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/controller.h"
#include "core/plugin_registry.h"
#include "core/robot_layout.h"
#include "core/weight_set.h"
#include "sim/rollout.h"

namespace locomod {

/// One module of a controller as read from its files: name (= behaviour, which names the
/// plugin), weights, and the advanced modules' activation schedule.
struct ControllerModuleSpec {
  std::string name;
  std::string path;  // weight file, for error messages
  WeightSet weights;
  std::vector<std::pair<double, double>> active_intervals_s;  // empty = always active
};

/// A controller's weight sets, read once; `locomod rollout` and `locomod eval` build every
/// rollout's Controller from it.
struct ControllerSpec {
  std::string path;
  WeightSet base;
  std::vector<ControllerModuleSpec> modules;

  bool has_module(const std::string& name) const;
  /// Drops the module called `name`; throws std::invalid_argument naming the modules there are.
  void remove_module(const std::string& name);
  /// "obstacle, posture" (or "none"), for error messages.
  std::string module_names() const;
};

/// Reads `path` as a controller file ({"format": "locomod.controller", ...}) or as one weight
/// set used as the base (locomod format or an original RL_job_*.json), then adds each of
/// `module_paths` as an always-active module named by its behaviour. Throws
/// std::runtime_error naming the file and the field, also for a module listed twice.
ControllerSpec read_controller_spec(const std::string& path, const std::vector<std::string>& module_paths = {});

/// Tells stderr when a weight set of `spec` was learned on another robot than `robot`: it may
/// still fit the robot's legs (make_controller() checks that), but it was not made for it.
void warn_other_robot(const ControllerSpec& spec, const std::string& robot);

/// A behaviour of an assembled controller with the parameters it runs with: what scores a rollout.
struct ScoredBehaviour {
  std::string name;
  const Behaviour* behaviour = nullptr;
  std::vector<double> params;
};

/// A Controller ready for run_rollout, the events its activation schedules imply, and its
/// behaviours (the base first, then the modules), whose rewards score the rollout.
struct AssembledController {
  Controller controller;
  std::vector<sim::ModuleEvent> events;
  std::vector<ScoredBehaviour> behaviours;
};

/// Base plus every module with its plugin, run with the parameters its weight set was learned
/// with (the plugin's defaults unless the set records others). A scheduled module is
/// active exactly within its intervals [t0, t1): a Deactivate event at 0 s, then Activate at
/// each t0 and Deactivate at each t1 (run_rollout applies events of equal time in list order,
/// and those at 0 s before the first control step). Throws std::runtime_error naming the
/// weight file when its plugin is not loaded or its set does not fit the robot's legs,
/// std::invalid_argument naming it when its params do not fit the plugin.
AssembledController make_controller(const ControllerSpec& spec, const PluginRegistry& plugins,
                                    const RobotLayout& robot);

}  // namespace locomod
