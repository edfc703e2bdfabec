#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sim/sensors.h"
#include "sim/waypoints.h"

using namespace locomod::sim;

namespace {

// The switches a tracker asked for, in order.
struct SwitchLog {
  std::vector<std::pair<std::string, double>> calls;
  ModuleSwitch sink() {
    return [this](const std::string& m, double a) { calls.emplace_back(m, a); };
  }
};

SceneWaypoint at(double x, double y, double spawn = 0) {
  SceneWaypoint w;
  w.position = {x, y};
  w.spawn_time_s = spawn;
  return w;
}

SceneWaypoint gate_at(double x, double y) {
  SceneWaypoint w = at(x, y);
  w.gate = true;
  return w;
}

}  // namespace

TEST_CASE("waypoints become active at their spawn time and advance when reached", "[waypoints]") {
  Scene s;
  s.waypoints = {at(1, 0, 2.0), at(2, 0)};
  WaypointTracker t(s);
  const ModuleSwitch c = [](const std::string&, double) {};
  CHECK(t.update(1.0, 0, 0, c) == nullptr);  // not spawned yet
  const SceneWaypoint* first = t.update(2.0, 0, 0, c);
  REQUIRE(first);
  CHECK(first->position[0] == 1);
  const SceneWaypoint* second = t.update(2.5, 0.9, 0, c);  // within 0.2 m of the first
  REQUIRE(second);
  CHECK(second->position[0] == 2);
  CHECK(t.update(3.0, 2.0, 0.1, c) == nullptr);
  CHECK(t.finished());
}

TEST_CASE("a gate is reached once passed, however far beside it", "[waypoints]") {
  Scene s;
  s.waypoints = {gate_at(1, 0), at(2, 1), at(3, 1)};
  WaypointTracker t(s);
  const ModuleSwitch c = [](const std::string&, double) {};
  CHECK(t.update(0, 0.9, 0.5, c)->position[0] == 1);  // 0.5 m beside it, not yet across
  const SceneWaypoint* after_gate = t.update(0, 1.05, 0.5, c);
  REQUIRE(after_gate);
  CHECK(after_gate->position[0] == 2);
  // A plain waypoint passed 0.5 m beside stays the target.
  CHECK(t.update(0, 2.5, 1.5, c)->position[0] == 2);
}

TEST_CASE("reaching a waypoint switches the advanced modules it names", "[waypoints]") {
  Scene s;
  s.waypoints = {at(1, 0), at(2, 0)};
  s.waypoints[0].activate = {"high", "low"};
  s.waypoints[1].deactivate = {"high"};
  WaypointTracker t(s);
  SwitchLog log;
  t.prime(log.sink());
  using Calls = std::vector<std::pair<std::string, double>>;
  CHECK(log.calls == Calls{{"high", 0.0}, {"low", 0.0}});  // they start switched off
  log.calls.clear();
  t.update(0, 1.0, 0, log.sink());
  CHECK(log.calls == Calls{{"high", 1.0}, {"low", 1.0}});
  log.calls.clear();
  t.update(0, 2.0, 0, log.sink());
  CHECK(log.calls == Calls{{"high", 0.0}});
}

TEST_CASE("removing a module with a fallback path switches to that path", "[waypoints]") {
  Scene s;
  s.waypoints = {at(1, 0)};
  s.fallback_waypoints["obstacle"] = {at(0.5, 1), at(1, 2)};
  WaypointTracker t(s);
  const ModuleSwitch c = [](const std::string&, double) {};
  CHECK_FALSE(t.on_module_removed("posture"));
  CHECK(t.update(0, 0, 0, c)->position[1] == 0);
  CHECK(t.on_module_removed("obstacle"));
  CHECK(t.update(0, 0, 0, c)->position[1] == 1);
}

TEST_CASE("a waypoint with a lookahead steers back onto the way to it", "[waypoints]") {
  Scene s;
  s.waypoints = {gate_at(1, 0), at(11, 0)};
  WaypointTracker plain(s);
  s.waypoints[1].lookahead_m = 0.5;
  WaypointTracker line(s);
  const ModuleSwitch c = [](const std::string&, double) {};
  // 0.1 m left of the way from the gate, 2 m along it.
  const SceneWaypoint* at_far = plain.update(0, 2.0, 0.0, c);
  REQUIRE(at_far);
  CHECK(at_far->from == std::array<double, 2>{1, 0});  // the way starts at the gate
  CHECK(heading_to(*at_far, 3.0, 0.1) == Approx(std::atan2(-0.1, 8.0)));
  const SceneWaypoint* along = line.update(0, 2.0, 0.0, c);
  REQUIRE(along);
  CHECK(heading_to(*along, 3.0, 0.1) == Approx(std::atan2(-0.1, 0.5)));
  // Near the end the target stops at the waypoint itself.
  CHECK(heading_to(*along, 10.8, 0.1) == Approx(std::atan2(-0.1, 0.2)));
}

TEST_CASE("the way to a path's first waypoint starts at the start, a fallback path's too", "[waypoints]") {
  Scene s;
  s.start_position = {0.2, -0.3, 0};  // as a randomised start moves it
  s.waypoints = {at(2, 0)};
  s.fallback_waypoints["obstacle"] = {at(1, 1), at(1, 2)};
  WaypointTracker t(s);
  const ModuleSwitch c = [](const std::string&, double) {};
  CHECK(t.update(0, 0.2, -0.3, c)->from == std::array<double, 2>{0.2, -0.3});
  REQUIRE(t.on_module_removed("obstacle"));
  CHECK(t.update(0, 0.2, -0.3, c)->from == std::array<double, 2>{0.2, -0.3});
  CHECK(t.update(0, 1.0, 1.0, c)->from == std::array<double, 2>{1, 1});
}
