#include "server/controller_assembly.h"

#include <catch2/catch.hpp>

#include "evaluation_test_support.h"

using namespace locomod;
using Action = sim::ModuleEvent::Action;

TEST_CASE("a single weight set is the base and extra module files become always-active modules") {
  test::TempDir dir("assembly");
  test::write_weight_files(dir.path());
  const ControllerSpec spec = read_controller_spec(dir.path() + "/base.json", {dir.path() + "/obstacle.json"});
  CHECK(spec.base.weights == test::walking_weights().weights);
  REQUIRE(spec.modules.size() == 1);
  CHECK(spec.modules[0].name == "obstacle");
  CHECK(spec.module_names() == "obstacle");
  AssembledController a = make_controller(spec, *test::plugins());
  CHECK(a.controller.has_module("obstacle"));
  CHECK(a.events.empty());
}

TEST_CASE("a controller file's activation intervals become activation events") {
  test::TempDir dir("assembly");
  test::write_weight_files(dir.path());
  write_weight_set(dir.path() + "/high.json", test::module_weights("high"));
  const std::string file = test::write_json(
      dir.path() + "/controller.json",
      {{"format", "locomod.controller"},
       {"version", 1},
       {"base", "base.json"},
       {"modules", {{{"weights", "obstacle.json"}}, {{"weights", "high.json"}, {"active", {{2.0, 4.0}, {6.0, 7.5}}}}}}});
  const ControllerSpec spec = read_controller_spec(file);
  REQUIRE(spec.modules.size() == 2);
  AssembledController a = make_controller(spec, *test::plugins());
  REQUIRE(a.events.size() == 4);
  CHECK((a.events[0].time_s == 2.0 && a.events[0].action == Action::Activate && a.events[0].module == "high"));
  CHECK((a.events[1].time_s == 4.0 && a.events[1].action == Action::Deactivate));
  CHECK((a.events[2].time_s == 6.0 && a.events[2].action == Action::Activate));
  CHECK((a.events[3].time_s == 7.5 && a.events[3].action == Action::Deactivate));

  // Scheduled to start at 2 s, the advanced module adds nothing at the first step; without the
  // schedule it does.
  ControllerSpec always = spec;
  always.modules[1].active_intervals_s.clear();
  AssembledController b = make_controller(always, *test::plugins());
  a.controller.step(SensorFrame{});
  b.controller.step(SensorFrame{});
  CHECK(a.controller.contributions()[2].value == JointTargets{});
  CHECK(b.controller.contributions()[2].value != JointTargets{});
}

TEST_CASE("an interval starting at 0 leaves the module active from the first step") {
  test::TempDir dir("assembly");
  test::write_weight_files(dir.path());
  ControllerSpec spec = read_controller_spec(dir.path() + "/base.json", {dir.path() + "/posture.json"});
  spec.modules[0].active_intervals_s = {{0.0, 3.0}};
  const AssembledController a = make_controller(spec, *test::plugins());
  REQUIRE(a.events.size() == 1);
  CHECK((a.events[0].time_s == 3.0 && a.events[0].action == Action::Deactivate));
}

TEST_CASE("assembly errors name the file") {
  test::TempDir dir("assembly");
  test::write_weight_files(dir.path());
  const std::string base = dir.path() + "/base.json", obstacle = dir.path() + "/obstacle.json";
  CHECK_THROWS_WITH(read_controller_spec(base, {obstacle, obstacle}), Catch::Contains(obstacle) && Catch::Contains("already"));
  CHECK_THROWS_WITH(read_controller_spec(dir.path() + "/missing.json"), Catch::Contains("missing.json"));
  write_weight_set(dir.path() + "/odd.json", test::module_weights("no_such_behaviour"));
  const ControllerSpec spec = read_controller_spec(base, {dir.path() + "/odd.json"});
  CHECK_THROWS_WITH(make_controller(spec, *test::plugins()), Catch::Contains("odd.json") && Catch::Contains("no_such_behaviour"));
  ControllerSpec s = read_controller_spec(base, {obstacle});
  CHECK_THROWS_WITH(s.remove_module("posture"), Catch::Contains("posture") && Catch::Contains("obstacle"));
  s.remove_module("obstacle");
  CHECK(s.module_names() == "none");
}
