#include <catch2/catch.hpp>

#include "core/controller.h"
#include "sim/waypoints.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

// An advanced module, whose signal is its activation: its contribution shows whether it is on.
Behaviour echo_plugin() {
  Behaviour b;
  b.name = "high";
  b.kind = "advanced";
  b.filter = FilterSource::Activation;
  return b;
}

double contribution(Controller& c, const std::string& module) {
  c.step(SensorFrame{});
  for (const auto& m : c.contributions())
    if (m.name == module) return m.value[1];
  FAIL("no module " << module);
  return 0;
}

SceneWaypoint at(double x, double y, double spawn = 0) {
  SceneWaypoint w;
  w.position = {x, y};
  w.spawn_time_s = spawn;
  return w;
}

}  // namespace

TEST_CASE("waypoints become active at their spawn time and advance when reached", "[waypoints]") {
  Scene s;
  s.waypoints = {at(1, 0, 2.0), at(2, 0)};
  WaypointTracker t(s);
  Controller c = test::idle_controller();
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
  s.start_position = {0, 0, 0};
  SceneWaypoint gate = at(1, 0);
  gate.gate = true;
  SceneWaypoint plain = at(2, 1);
  s.waypoints = {gate, plain, at(3, 1)};
  WaypointTracker t(s);
  Controller c = test::idle_controller();
  CHECK(t.update(0, 0.9, 0.5, c)->position[0] == 1);  // 0.5 m beside it, not yet across
  const SceneWaypoint* after_gate = t.update(0, 1.05, 0.5, c);
  REQUIRE(after_gate);
  CHECK(after_gate->position[0] == 2);
  // A plain waypoint passed 0.5 m beside stays the target.
  CHECK(t.update(0, 2.5, 1.5, c)->position[0] == 2);
}

TEST_CASE("reaching a waypoint switches the advanced modules it names", "[waypoints]") {
  const Behaviour plugin = echo_plugin();
  const WeightSet module = test::flat_set(test::morf(), "module", 0.1);
  Controller c = test::idle_controller();
  c.add_module("high", &plugin, module);
  c.reset(300);

  Scene s;
  s.waypoints = {at(1, 0), at(2, 0)};
  s.waypoints[0].activate = {"high", "low"};  // "low" is not in the controller: ignored
  s.waypoints[1].deactivate = {"high"};
  WaypointTracker t(s);
  t.prime(c);
  CHECK(contribution(c, "high") == 0);  // starts switched off
  t.update(0, 1.0, 0, c);
  CHECK(contribution(c, "high") != 0);
  t.update(0, 2.0, 0, c);
  CHECK(contribution(c, "high") == 0);
}

TEST_CASE("removing a module with a fallback path switches to that path", "[waypoints]") {
  Scene s;
  s.waypoints = {at(1, 0)};
  s.fallback_waypoints["obstacle"] = {at(0.5, 1), at(1, 2)};
  WaypointTracker t(s);
  Controller c = test::idle_controller();
  CHECK_FALSE(t.on_module_removed("posture"));
  CHECK(t.update(0, 0, 0, c)->position[1] == 0);
  CHECK(t.on_module_removed("obstacle"));
  CHECK(t.update(0, 0, 0, c)->position[1] == 1);
}
