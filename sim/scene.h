// A scene: the static world a rollout runs in (ground, obstacles, targets, start pose, goal),
// loaded from environments/*.json with its named parameters already substituted.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace locomod::sim {

using Vec3 = std::array<double, 3>;

/// An axis-aligned-in-its-own-frame box: plates, bars, blocks, walls, steps.
struct SceneBox {
  std::string name;
  Vec3 size{};          // full extents x, y, z (m)
  Vec3 position{};      // centre, world frame
  Vec3 rpy{};           // orientation (rad)
  double friction = 1.0;
  bool obstacle = true; // counts for leg-obstacle touches (false for ground-like pieces)
};

/// A cylinder, e.g. a pipe to climb; axis along its local x after rpy is applied.
struct SceneCylinder {
  std::string name;
  double radius = 0.0;
  double length = 0.0;
  Vec3 position{};
  Vec3 rpy{};
  double friction = 1.0;
  bool obstacle = true;
};

/// A heading target. It becomes active at spawn_time_s (or once the previous one is reached)
/// and counts as reached within reach_radius_m (xy), or, for a gate, once the body has passed
/// the line through it square to the way from the previous waypoint (the start for a path's
/// first). Reaching it may switch advanced modules.
struct SceneWaypoint {
  std::array<double, 2> position{};
  double spawn_time_s = 0.0;
  double reach_radius_m = 0.2;
  bool gate = false;
  /// More than 0: steer along the way to this waypoint rather than at it, at the point this far
  /// ahead of the body's foot on that line (never past the waypoint), so that a robot pushed
  /// off the line is led back onto it.
  double lookahead_m = 0.0;
  std::vector<std::string> activate;    // advanced modules switched on when reached
  std::vector<std::string> deactivate;  // ... and off
  /// Where the way to it starts: the path's previous waypoint, or the start for its first.
  /// Set by the WaypointTracker that follows the path (the start may be randomised).
  std::array<double, 2> from{};
};

/// An axis-aligned region; the rollout succeeded when the body centre enters it.
struct SceneGoal {
  bool defined = false;
  Vec3 min{};
  Vec3 max{};
};

/// Everything a rollout needs to know about the world. Parameters are substituted at load time.
struct Scene {
  std::string name;
  std::string path;                       // file it came from, for error messages
  double ground_friction = 1.0;
  bool ground = true;                     // infinite plane at z = 0
  std::vector<SceneBox> boxes;
  std::vector<SceneCylinder> cylinders;
  std::vector<SceneWaypoint> waypoints;   // followed in order
  /// Alternative waypoint paths, taken when the named module is removed (a sensor fault).
  std::map<std::string, std::vector<SceneWaypoint>> fallback_waypoints;
  Vec3 start_position{0.0, 0.0, 0.0};     // body centre xy; z = 0 means "drop onto the ground"
  double start_yaw = 0.0;                 // rad; 0 = facing world +x
  SceneGoal goal;
  double com_noise_std = 0.0;             // std dev of the centre-of-mass offset (m), paper S1
  std::map<std::string, double> parameters;  // the resolved named parameters, for reports
};

}  // namespace locomod::sim
