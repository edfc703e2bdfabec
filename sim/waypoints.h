// Follows a scene's waypoints: which target is active, when it is reached, and which
// advanced modules reaching it switches on or off.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/scene.h"

namespace locomod::sim {

/// Where a path's module switches go (module, activation 0 or 1): a Controller in the same
/// process, or the commands an operator sends a robot. Modules the receiver lacks are its to skip.
using ModuleSwitch = std::function<void(const std::string& module, double activation)>;

/// The waypoint path of one rollout; it switches to a fallback path when a module is removed.
class WaypointTracker {
 public:
  explicit WaypointTracker(const Scene& scene);

  /// Sets activation 0 on every module that some waypoint activates.
  void prime(const ModuleSwitch& set) const;
  /// Advances past reached waypoints (switching their modules) and returns the active one,
  /// or nullptr when none is active (not spawned yet, or all reached).
  const SceneWaypoint* update(double time_s, double x, double y, const ModuleSwitch& set);
  /// Takes the scene's fallback path for `module` if it has one; returns whether it did.
  bool on_module_removed(const std::string& module);
  bool finished() const { return next_ >= path_.size(); }

 private:
  void follow(const std::vector<SceneWaypoint>& path);
  bool reached(size_t i, double x, double y) const;
  const Scene& scene_;
  std::vector<SceneWaypoint> path_;
  size_t next_ = 0;
};

}  // namespace locomod::sim
