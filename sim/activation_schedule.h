// When each module is switched on, off or out during a rollout, decided in one place: the timed
// events (a controller's activation schedule, sensor faults) and the scene's waypoints.
#pragma once

#include <vector>

#include "sim/rollout.h"
#include "sim/scene.h"
#include "sim/waypoints.h"

namespace locomod::sim {

/// The activation of one rollout's modules. Events of equal time apply in list order; a removal
/// also switches the waypoints to the scene's fallback path for that module.
class ActivationSchedule {
 public:
  /// Throws std::invalid_argument for an event naming a module `controller` does not have.
  ActivationSchedule(const Scene& scene, std::vector<ModuleEvent> events, const Controller& controller);

  /// Before the first step: modules a waypoint switches on start off, then the events due at
  /// 0 s apply.
  void start(Controller& controller);
  /// At time t with the body at (x, y): the events due, then the switches of the waypoints
  /// reached; returns the active waypoint, or nullptr.
  const SceneWaypoint* advance(double t, double x, double y, Controller& controller);
  /// The waypoints only (where the robot stands before the first step and after the last).
  const SceneWaypoint* track(double t, double x, double y, Controller& controller);

 private:
  void apply(const ModuleEvent& e, Controller& controller);

  std::vector<ModuleEvent> events_;
  size_t next_ = 0;
  WaypointTracker waypoints_;
};

}  // namespace locomod::sim
