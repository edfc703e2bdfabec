// Follows a scene's waypoints: which target is active, when it is reached, and which
// advanced modules reaching it switches on or off.
#pragma once

#include <string>
#include <vector>

#include "sim/scene.h"

namespace locomod {
class Controller;
}

namespace locomod::sim {

/// The waypoint path of one rollout; it switches to a fallback path when a module is removed.
class WaypointTracker {
 public:
  explicit WaypointTracker(const Scene& scene);

  /// Sets activation 0 on every module of the controller that some waypoint activates.
  void prime(Controller& controller) const;
  /// Advances past reached waypoints (switching their modules) and returns the active one,
  /// or nullptr when none is active (not spawned yet, or all reached).
  const SceneWaypoint* update(double time_s, double x, double y, Controller& controller);
  /// Takes the scene's fallback path for `module` if it has one; returns whether it did.
  bool on_module_removed(const std::string& module);
  bool finished() const { return next_ >= path_.size(); }

 private:
  bool reached(size_t i, double x, double y) const;
  const Scene& scene_;
  std::vector<SceneWaypoint> path_;
  size_t next_ = 0;
};

}  // namespace locomod::sim
