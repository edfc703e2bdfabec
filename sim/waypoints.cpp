#include "sim/waypoints.h"

#include <cmath>

namespace locomod::sim {
namespace {

void switch_modules(const SceneWaypoint& w, const ModuleSwitch& set) {
  for (const std::string& m : w.activate) set(m, 1.0);
  for (const std::string& m : w.deactivate) set(m, 0.0);
}

}  // namespace

WaypointTracker::WaypointTracker(const Scene& scene) : scene_(scene) { follow(scene.waypoints); }

void WaypointTracker::follow(const std::vector<SceneWaypoint>& path) {
  path_ = path;
  next_ = 0;
  for (size_t i = 0; i < path_.size(); ++i)
    path_[i].from = i ? path_[i - 1].position
                      : std::array<double, 2>{scene_.start_position[0], scene_.start_position[1]};
}

void WaypointTracker::prime(const ModuleSwitch& set) const {
  auto prime_path = [&](const std::vector<SceneWaypoint>& path) {
    for (const SceneWaypoint& w : path)
      for (const std::string& m : w.activate) set(m, 0.0);
  };
  prime_path(scene_.waypoints);
  for (const auto& [module, path] : scene_.fallback_waypoints) prime_path(path);
}

bool WaypointTracker::reached(size_t i, double x, double y) const {
  const SceneWaypoint& w = path_[i];
  const double dx = x - w.position[0], dy = y - w.position[1];
  if (std::hypot(dx, dy) <= w.reach_radius_m) return true;
  if (!w.gate) return false;
  const double way_x = w.position[0] - w.from[0], way_y = w.position[1] - w.from[1];
  return (way_x != 0 || way_y != 0) && dx * way_x + dy * way_y >= 0;
}

const SceneWaypoint* WaypointTracker::update(double time_s, double x, double y, const ModuleSwitch& set) {
  while (next_ < path_.size()) {
    const SceneWaypoint& w = path_[next_];
    if (time_s < w.spawn_time_s) return nullptr;
    if (!reached(next_, x, y)) return &w;
    switch_modules(w, set);
    ++next_;
  }
  return nullptr;
}

bool WaypointTracker::on_module_removed(const std::string& module) {
  const auto it = scene_.fallback_waypoints.find(module);
  if (it == scene_.fallback_waypoints.end()) return false;
  follow(it->second);
  return true;
}

}  // namespace locomod::sim
