#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deploy_test_support.h"
#include "server/deploy/simulated_robot.h"
#include "sim/scene_loader.h"

using namespace locomod;
using namespace locomod::deploy;

namespace {

using test::FakeSimLink;

SimRobotOptions fast(double seconds) {
  SimRobotOptions o;
  o.seconds = seconds;
  o.speed = 100;  // the test need not wait in real time
  return o;
}

}  // namespace

TEST_CASE("a simulated robot publishes a robot's readings each step and runs on the targets it gets",
          "[simulated_robot]") {
  const sim::RobotModel& robot = sim::robot_model("morf");
  const sim::Scene scene = sim::load_scene("base", {}, robot.scene_variables());
  FakeSimLink link;
  link.stance = robot.stance.joints;
  link.status = R"({"state": "running", "modules": []})";
  SimRobotOptions o = fast(1.5);
  o.faults = {parse_sensor_fault("imu-silent@0.5:0.6"), parse_sensor_fault("imu-nan@1:1.1")};
  o.commands = {parse_timed_command("0.25:disable obstacle")};
  o.stop_runtime = true;
  SimulatedRobot session(robot, scene, link, o, [](const std::string&) {});
  const SimRobotResult r = session.run([] { return true; });
  CHECK(r.failure.empty());
  CHECK(r.steps == 90);
  REQUIRE(link.published.size() >= 90);
  const RobotReadings& last = link.published.back();
  CHECK(int(last.joints.size()) == robot.joint_count());
  CHECK(std::abs(last.orientation.w()) == Approx(1).margin(0.01));  // standing level, facing ahead
  int silent = 0, nan = 0;
  for (const RobotReadings& p : link.published) {
    silent += p.publish_imu ? 0 : 1;
    nan += std::isnan(p.orientation.w()) ? 1 : 0;
  }
  CHECK(silent == 6);  // 0.5 to 0.6 s at 60 Hz
  CHECK(nan == 6);
  CHECK(link.commands == std::vector<std::string>{"disable obstacle", "stop"});
  const nlohmann::json j = nlohmann::json::parse(to_json(r, scene, 0));
  CHECK(j["steps"] == 90);
  CHECK(j["path"] == "main");
}

TEST_CASE("when the runtime reports a module out, the operator takes the scene's fallback path", "[simulated_robot]") {
  const sim::RobotModel& robot = sim::robot_model("morf");
  const sim::Scene scene = sim::load_scene("primitive_course", {}, robot.scene_variables());
  FakeSimLink link;
  link.stance = robot.stance.joints;
  link.status = R"({"state": "running", "modules": [{"name": "obstacle", "present": true, "enabled": false}]})";
  SimulatedRobot session(robot, scene, link, fast(0.2), [](const std::string&) {});
  const SimRobotResult r = session.run([] { return true; });
  CHECK(r.path == "fallback for obstacle");
  CHECK(link.published.back().heading.has_value());  // the operator steers to the path's waypoint
  // The fallback path's first waypoint (1.2, 0) rather than the main path's (1.7, 0): the same
  // heading from the start, so tell them apart by the path name above and the event log.
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].find("fallback path for obstacle") != std::string::npos);
}

TEST_CASE("the operator says a module switch again while the runtime's status disagrees", "[simulated_robot]") {
  const sim::RobotModel& robot = sim::robot_model("morf");
  const sim::Scene scene = sim::load_scene("advanced_course", {}, robot.scene_variables());
  FakeSimLink link;
  link.stance = robot.stance.joints;
  // The path starts with "high" off; this runtime never heard it (the command went before it listened).
  link.status = R"({"state": "running", "modules": [{"name": "high", "present": true, "enabled": true, "activation": 1}]})";
  SimulatedRobot session(robot, scene, link, fast(3.0), [](const std::string&) {});
  session.run([] { return true; });
  // Primed, then said again every 0.25 s while the status says 1: before the robot is put down
  // (5 s of trying, then it starts anyway) and while it walks. The wait runs on wall time, so a
  // loaded machine says it fewer times there; the 3 s walk, on simulated time, says it 11 times.
  const auto said = std::count(link.commands.begin(), link.commands.end(), std::string("deactivate high"));
  CHECK(said >= 12);
  CHECK(std::count(link.commands.begin(), link.commands.end(), std::string("deactivate low")) == 1);  // not listed
}

TEST_CASE("a simulated robot without a controller ends saying so", "[simulated_robot]") {
  struct Silent : FakeSimLink {
    std::optional<std::vector<double>> latest_targets(uint64_t* n) override {
      *n = 0;
      return std::nullopt;
    }
  };
  const sim::RobotModel& robot = sim::robot_model("morf");
  const sim::Scene scene = sim::load_scene("base", {}, robot.scene_variables());
  Silent link;
  SimRobotOptions o = fast(1);
  o.wait_s = 0.05;
  SimulatedRobot session(robot, scene, link, o, [](const std::string&) {});
  const SimRobotResult r = session.run([] { return true; });
  CHECK(r.failure.find("no joint targets within") != std::string::npos);
  CHECK_FALSE(link.published.empty());  // it published the hanging robot's readings while it waited
}

TEST_CASE("the hanging robot publishes measured joints, and is put down only once the runtime's status says "
          "the controller started",
          "[simulated_robot]") {
  const sim::RobotModel& robot = sim::robot_model("morf");
  const sim::Scene scene = sim::load_scene("base", {}, robot.scene_variables());
  struct Ramping : FakeSimLink {
    size_t polls = 0;
    std::optional<std::string> latest_status(double* received_s) override {
      if (received_s) *received_s = 0;
      // No status, then "ramping" for a while, then "running".
      ++polls;
      if (polls < 5) return std::nullopt;
      return std::string(polls < 30 ? R"({"state": "ramping"})" : R"({"state": "running"})");
    }
  };
  Ramping link;
  link.stance = robot.stance.joints;
  SimulatedRobot session(robot, scene, link, fast(0.1), [](const std::string&) {});
  const SimRobotResult r = session.run([] { return true; });
  CHECK(r.failure.empty());
  // Hanging: every message carries the joints, where the targets it got put them.
  REQUIRE(link.published.size() > 20);
  CHECK(link.published[0].publish_joints);
  CHECK(link.published[0].joints == robot.stance.joints);
  CHECK(link.published.size() - r.steps >= 20);  // the polls while it said "ramping"
}
