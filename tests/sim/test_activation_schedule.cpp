#include "sim/activation_schedule.h"

#include <catch2/catch.hpp>

#include "core/controller.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

using Action = ModuleEvent::Action;

// An advanced module, whose signal is its activation: its contribution shows whether it is on.
Behaviour advanced(const char* name) {
  Behaviour b;
  b.name = name;
  b.kind = "advanced";
  b.filter = FilterSource::Activation;
  return b;
}

const Behaviour kHigh = advanced("high"), kLow = advanced("low");

Controller with_modules() {
  Controller c = test::idle_controller();
  c.add_module("high", &kHigh, test::flat_set(test::morf(), "high", 0.1));
  c.add_module("low", &kLow, test::flat_set(test::morf(), "low", 0.1));
  c.reset(300);
  return c;
}

bool on(Controller& c, const std::string& module) {
  c.step(SensorFrame{});
  for (const auto& m : c.contributions())
    if (m.name == module) return m.value[1] != 0;
  return false;
}

SceneWaypoint at(double x, double y) {
  SceneWaypoint w;
  w.position = {x, y};
  return w;
}

}  // namespace

TEST_CASE("timed events apply in time order, equal times in list order, after the waypoints' priming",
          "[activation_schedule]") {
  Scene s;
  s.waypoints = {at(1, 0)};
  s.waypoints[0].activate = {"high"};
  Controller c = with_modules();
  ActivationSchedule schedule(s, {{2.0, Action::Deactivate, "low"}, {0.0, Action::Activate, "high"},
                                  {2.0, Action::Activate, "low"}},
                              c);
  schedule.start(c);
  CHECK(on(c, "high"));  // primed off by its waypoint, then switched on by the event at 0 s
  schedule.advance(1.0, 0, 0, c);
  CHECK(on(c, "low"));
  schedule.advance(2.0, 0, 0, c);
  CHECK(on(c, "low"));  // Deactivate then Activate at 2 s: the later one in the list wins
}

TEST_CASE("a waypoint reached switches its modules, a removal takes the fallback path", "[activation_schedule]") {
  Scene s;
  s.waypoints = {at(1, 0)};
  s.waypoints[0].deactivate = {"high"};
  s.fallback_waypoints["low"] = {at(0, 5)};
  Controller c = with_modules();
  ActivationSchedule schedule(s, {{1.0, Action::Remove, "low"}}, c);
  schedule.start(c);
  CHECK(schedule.track(0.0, 0, 0, c)->position[0] == 1);
  CHECK(schedule.advance(0.5, 1, 0, c) == nullptr);  // reached: high off, path done
  CHECK_FALSE(on(c, "high"));
  CHECK(schedule.advance(1.0, 1, 0, c)->position[1] == 5);  // low removed: its fallback path
  CHECK_FALSE(c.has_module("low"));
}

TEST_CASE("an event naming a module the controller lacks is refused up front", "[activation_schedule]") {
  Controller c = with_modules();
  CHECK_THROWS_WITH(ActivationSchedule(Scene{}, {{3.0, Action::Remove, "pipe"}}, c),
                    Catch::Contains("no module 'pipe'"));
}
