#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "deploy_test_support.h"
#include "server/deploy/sim_operator.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

using namespace locomod;
using namespace locomod::deploy;

TEST_CASE("timed commands parse, or say what was expected", "[sim_operator]") {
  CHECK(parse_timed_command("5:disable obstacle").command == "disable obstacle");
  CHECK(parse_timed_command("5:disable obstacle").time_s == 5);
  CHECK_THROWS_WITH(parse_timed_command("soon:stop"), Catch::Contains("not a time in seconds"));
  CHECK_THROWS_WITH(parse_timed_command("5:"), Catch::Contains("expected SECONDS:COMMAND"));
}

TEST_CASE("timed commands go out in time order, each once, when due", "[sim_operator]") {
  test::FakeSimLink link;
  SimOperator op(link, {parse_timed_command("2:pause"), parse_timed_command("1:disable obstacle")});
  std::vector<std::string> events, logged;
  auto log = [&](const std::string& l) { logged.push_back(l); };
  op.send_due(0.5, events, log);
  CHECK(link.commands.empty());
  op.send_due(1.0, events, log);
  CHECK(link.commands == std::vector<std::string>{"disable obstacle"});
  op.send_due(5.0, events, log);
  op.send_due(6.0, events, log);
  CHECK(link.commands == std::vector<std::string>{"disable obstacle", "pause"});
  REQUIRE(events.size() == 2);
  CHECK(events[0] == "at 1.00 s: sent 'disable obstacle'");
  CHECK(logged.size() == 2);
}

TEST_CASE("a switch is said again while the status disagrees, at most once per repeat period", "[sim_operator]") {
  test::FakeSimLink link;
  SimOperator op(link, {});
  CHECK(op.reconciled(nlohmann::json(), 0));  // nothing wanted: nothing to set
  op.at(0);
  op.switcher()("high", 1.0);
  CHECK(link.commands == std::vector<std::string>{"activate high"});
  const nlohmann::json off = {{"modules", {{{"name", "high"}, {"activation", 0.0}}}}};
  CHECK_FALSE(op.reconciled(off, 0.1));
  CHECK(link.commands.size() == 1);  // said 0.1 s ago
  CHECK_FALSE(op.reconciled(off, 0.3));
  CHECK(link.commands.size() == 2);
  CHECK(op.reconciled({{"modules", {{{"name", "high"}, {"activation", 1.0}}}}}, 0.4));
  CHECK_FALSE(op.reconciled(nlohmann::json(), 0.5));  // no status yet: not set
}

TEST_CASE("a module reported out for the first time takes the scene's fallback path", "[sim_operator]") {
  test::FakeSimLink link;
  SimOperator op(link, {});
  const sim::RobotModel& robot = sim::robot_model("morf");
  const sim::Scene scene = sim::load_scene("primitive_course", {}, robot.scene_variables());
  sim::WaypointTracker path(scene);
  CHECK(op.take_fallbacks(nlohmann::json(), path).empty());
  const nlohmann::json out = {{"modules", {{{"name", "obstacle"}, {"enabled", false}}, {{"name", "posture"}}}}};
  CHECK(op.take_fallbacks(out, path) == std::vector<std::string>{"obstacle"});
  CHECK(op.take_fallbacks(out, path).empty());  // once
}
