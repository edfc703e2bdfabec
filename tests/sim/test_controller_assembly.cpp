#include <catch2/catch.hpp>
#include <cstring>

#include "../server/evaluation_test_support.h"
#include "sim/controller_assembly.h"
#include "sim/robot_model.h"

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
  AssembledController a = make_controller(spec, *test::plugins(), sim::robot_model("morf").layout);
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
       {"modules",
        {{{"weights", "obstacle.json"}}, {{"weights", "high.json"}, {"active", {{2.0, 4.0}, {6.0, 7.5}}}}}}});
  const ControllerSpec spec = read_controller_spec(file);
  REQUIRE(spec.modules.size() == 2);
  const AssembledController a = make_controller(spec, *test::plugins(), sim::robot_model("morf").layout);
  REQUIRE(a.events.size() == 5);
  CHECK((a.events[0].time_s == 0.0 && a.events[0].action == Action::Deactivate && a.events[0].module == "high"));
  CHECK((a.events[1].time_s == 2.0 && a.events[1].action == Action::Activate));
  CHECK((a.events[2].time_s == 4.0 && a.events[2].action == Action::Deactivate));
  CHECK((a.events[3].time_s == 6.0 && a.events[3].action == Action::Activate));
  CHECK((a.events[4].time_s == 7.5 && a.events[4].action == Action::Deactivate));
}

namespace {

RolloutMetrics one_second(AssembledController a) {
  sim::RolloutOptions o;
  o.seconds = 1;
  o.seed = 4;
  o.events = a.events;
  sim::Scene flat;
  return sim::run_rollout(sim::robot_model("morf"), flat, a.controller, o).metrics;
}

bool same(const RolloutMetrics& x, const RolloutMetrics& y) { return std::memcmp(&x, &y, sizeof x) == 0; }

}  // namespace

TEST_CASE("before its first interval a scheduled advanced module changes nothing in a rollout") {
  test::TempDir dir("assembly");
  test::write_weight_files(dir.path());
  write_weight_set(dir.path() + "/high.json", test::module_weights("high"));
  ControllerSpec spec = read_controller_spec(dir.path() + "/base.json", {dir.path() + "/high.json"});
  const RolloutMetrics always = one_second(make_controller(spec, *test::plugins(), sim::robot_model("morf").layout));
  spec.modules[0].active_intervals_s = {{2.0, 4.0}};
  const RolloutMetrics later = one_second(make_controller(spec, *test::plugins(), sim::robot_model("morf").layout));
  spec.modules.clear();
  const RolloutMetrics base_only = one_second(make_controller(spec, *test::plugins(), sim::robot_model("morf").layout));
  CHECK(same(later, base_only));
  CHECK_FALSE(same(always, base_only));
}

TEST_CASE("an interval starting at 0 leaves the module active from the first step") {
  test::TempDir dir("assembly");
  test::write_weight_files(dir.path());
  ControllerSpec spec = read_controller_spec(dir.path() + "/base.json", {dir.path() + "/posture.json"});
  spec.modules[0].active_intervals_s = {{0.0, 3.0}};
  const AssembledController a = make_controller(spec, *test::plugins(), sim::robot_model("morf").layout);
  // Deactivate and Activate at 0 s, in that order, so the module runs from the first step.
  REQUIRE(a.events.size() == 3);
  CHECK(
      (a.events[0].action == Action::Deactivate && a.events[1].action == Action::Activate && a.events[1].time_s == 0));
  CHECK((a.events[2].time_s == 3.0 && a.events[2].action == Action::Deactivate));
}

TEST_CASE("a module runs with the parameters its weight set was learned with") {
  test::TempDir dir("assembly");
  test::write_weight_files(dir.path());
  WeightSet muted = test::module_weights("posture");
  muted.params = {{"roll_gain", 0.0}};  // the filter's input is then 0 whatever the tilt
  write_weight_set(dir.path() + "/muted.json", muted);
  const std::string base = dir.path() + "/base.json";
  const RolloutMetrics base_only = one_second(make_controller(read_controller_spec(base), *test::plugins(), sim::robot_model("morf").layout));
  const RolloutMetrics with_defaults =
      one_second(make_controller(read_controller_spec(base, {dir.path() + "/posture.json"}), *test::plugins(), sim::robot_model("morf").layout));
  const RolloutMetrics with_muted =
      one_second(make_controller(read_controller_spec(base, {dir.path() + "/muted.json"}), *test::plugins(), sim::robot_model("morf").layout));
  CHECK_FALSE(same(with_defaults, base_only));
  CHECK(same(with_muted, base_only));
}

TEST_CASE("assembly errors name the file") {
  test::TempDir dir("assembly");
  test::write_weight_files(dir.path());
  const std::string base = dir.path() + "/base.json", obstacle = dir.path() + "/obstacle.json";
  CHECK_THROWS_WITH(read_controller_spec(base, {obstacle, obstacle}),
                    Catch::Contains(obstacle) && Catch::Contains("already"));
  CHECK_THROWS_WITH(read_controller_spec(dir.path() + "/missing.json"), Catch::Contains("missing.json"));
  write_weight_set(dir.path() + "/odd.json", test::module_weights("no_such_behaviour"));
  const ControllerSpec spec = read_controller_spec(base, {dir.path() + "/odd.json"});
  CHECK_THROWS_WITH(make_controller(spec, *test::plugins(), sim::robot_model("morf").layout),
                    Catch::Contains("odd.json") && Catch::Contains("no_such_behaviour"));
  WeightSet stale = test::module_weights("posture");
  stale.params = {{"no_such_param", 1.0}};
  write_weight_set(dir.path() + "/stale.json", stale);
  CHECK_THROWS_WITH(make_controller(read_controller_spec(base, {dir.path() + "/stale.json"}), *test::plugins(), sim::robot_model("morf").layout),
                    Catch::Contains("stale.json") && Catch::Contains("params.no_such_param"));
  ControllerSpec s = read_controller_spec(base, {obstacle});
  CHECK_THROWS_WITH(s.remove_module("posture"), Catch::Contains("posture") && Catch::Contains("obstacle"));
  s.remove_module("obstacle");
  CHECK(s.module_names() == "none");
}
