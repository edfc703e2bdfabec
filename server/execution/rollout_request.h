// One rollout named by files and names, as `locomod rollout` and the Python module take it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.h"
#include "server/execution/rollout_service.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"
#include "sim/scene_loader.h"

namespace locomod {

/// What to run: a robot, a scene with its parameter overrides, a controller file plus module
/// weight sets, and the rollout's options (removals are sensor faults at a time).
struct RolloutRequest {
  std::string robot = sim::kDefaultRobot;
  std::string scene, controller;
  std::vector<std::string> modules;
  sim::SceneOverrides overrides;
  std::vector<sim::ModuleEvent> removals;
  double seconds = 6;
  uint64_t seed = 0;
  bool stop_at_goal = false;
};

/// A finished request: the scene's name, the seed and what the rollout measured.
struct RequestedRollout {
  std::string scene;
  uint64_t seed = 0;
  ScoredRollout result;
  /// Every metric, "failure", "scene", "seed" and "rewards": what `locomod rollout --json` prints.
  nlohmann::json to_json() const;
};

/// Loads what `request` names (errors name the file or field), warns on stderr when a weight set
/// was learned on another robot, and runs it, recording every step into `recorder` when given.
RequestedRollout run_rollout_request(const RolloutRequest& request, const PluginRegistry& plugins,
                                     sim::Recorder* recorder = nullptr);

}  // namespace locomod
