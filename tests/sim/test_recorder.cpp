#include <catch2/catch.hpp>

#include "sim/recorder.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

/// The committed base controller plus one plugin-less module whose signals are fixed.
Controller walking_controller() {
  WeightSet module = test::flat_set(test::morf(), "push");
  for (int i = 0; i < 60; ++i) module.weights[i] = 0.02 * ((i % 3) - 1);
  Controller c(read_weight_set(locomod_home() + "/weights/morf/base.json"), test::morf().layout);
  c.add_module("push", nullptr, module);
  c.set_signals("push", {1, 1, 1, 1, 1, 1});
  return c;
}

Scene scene_with_bodies() {
  Scene s = test::flat_scene();
  SceneBox plate;
  plate.name = "plate";
  plate.size = {0.4, 0.3, 0.02};
  plate.position = {1.0, 0.0, 0.01};
  s.boxes.push_back(plate);
  SceneCylinder pipe;
  pipe.name = "pipe";
  pipe.radius = 0.1;
  pipe.length = 2.0;
  pipe.position = {2.0, 0.0, 0.1};
  s.cylinders.push_back(pipe);
  return s;
}

nlohmann::json record(Controller& c, const Scene& scene, double seconds, std::vector<ModuleEvent> events = {}) {
  Recorder rec;
  RolloutOptions o;
  o.seconds = seconds;
  o.recorder = &rec;
  o.events = std::move(events);
  run_rollout(robot_model("morf"), scene, c, o);
  return rec.to_json();
}

}  // namespace

TEST_CASE("a recorder gets one frame per control step with every link and the sensors", "[recorder]") {
  Controller c = test::idle_controller();
  const nlohmann::json j = record(c, test::flat_scene(), 0.5);
  CHECK(j["format"] == "locomod.recording");
  CHECK(j["version"] == 2);
  CHECK(j["frames"].size() == 30);
  CHECK(j["links"].size() == 19);
  CHECK(j["frames"][0]["poses"].size() == 19);
  CHECK(j["frames"][0]["poses"][0].size() == 7);
  CHECK(j["frames"][29]["t"].get<double>() == Approx(29.0 / 60));
  CHECK(j["frames"][0]["sensors"]["foot_contact"].size() == 6);
  CHECK(j["links"][0]["shapes"][0]["type"] == "box");
  CHECK(j["joints"].size() == 18);
  CHECK(j["joints"][0] == "BC0");
}

TEST_CASE("every frame holds 18 targets, 18 positions and 18 values per module that sum to the targets",
          "[recorder]") {
  Controller c = walking_controller();
  const nlohmann::json j = record(c, test::flat_scene(), 2);
  REQUIRE(j["modules"] == nlohmann::json({"base", "push"}));
  const RobotModel& robot = robot_model("morf");
  double largest_push = 0, largest_error = 0;
  for (const nlohmann::json& f : j["frames"]) {
    // What the servos were asked for: the targets clamped to the joint ranges.
    std::vector<double> commanded;
    robot.to_sim(f["targets"].get<JointTargets>(), commanded);
    REQUIRE(f["targets"].size() == 18);
    REQUIRE(f["positions"].size() == 18);
    REQUIRE(f["contributions"].size() == 2);
    for (int k = 0; k < 18; ++k) {
      const double sum = f["contributions"][0][k].get<double>() + f["contributions"][1][k].get<double>();
      // The controller forms a target as base plus each module's share (core/controller.cpp).
      CHECK(sum == Approx(f["targets"][k].get<double>()).margin(3e-5));
      largest_push = std::max(largest_push, std::abs(f["contributions"][1][k].get<double>()));
      largest_error =
          std::max(largest_error, std::abs(f["positions"][k].get<double>() - robot.to_controller(k, commanded[k])));
    }
  }
  CHECK(largest_push > 0.01);  // the module did contribute
  // The servos track the commands: measured positions are near them, yet not copies of them.
  CHECK(largest_error > 1e-4);
  CHECK(largest_error < 0.5);
}

TEST_CASE("a module removed in the middle of a rollout has no contribution after its removal", "[recorder]") {
  Controller c = walking_controller();
  const nlohmann::json j = record(c, test::flat_scene(), 1, {{0.5, ModuleEvent::Action::Remove, "push"}});
  const nlohmann::json& frames = j["frames"];
  CHECK(frames[29]["contributions"][1].is_array());
  CHECK(frames[30]["contributions"][1].is_null());
  for (int k = 0; k < 18; ++k)
    CHECK(frames[30]["contributions"][0][k].get<double>() == Approx(frames[30]["targets"][k].get<double>()).margin(1e-5));
}

TEST_CASE("the recording holds the scene's bodies, cylinders turned to stand along their z", "[recorder]") {
  Controller c = test::idle_controller();
  const nlohmann::json scene = record(c, scene_with_bodies(), 0.1)["scene"];
  CHECK(scene["ground"] == true);
  REQUIRE(scene["bodies"].size() == 2);
  const nlohmann::json& plate = scene["bodies"][0];
  CHECK(plate["name"] == "plate");
  CHECK(plate["type"] == "box");
  CHECK(plate["size"] == nlohmann::json({0.4, 0.3, 0.02}));
  CHECK(plate["xyz"] == nlohmann::json({1.0, 0.0, 0.01}));
  CHECK(plate["quat"] == nlohmann::json({1.0, 0.0, 0.0, 0.0}));
  const nlohmann::json& pipe = scene["bodies"][1];
  CHECK(pipe["type"] == "cylinder");
  CHECK(pipe["size"] == nlohmann::json({0.1, 2.0, 0.0}));
  // A quarter turn about y takes the shape's z onto the world's x, the pipe's axis.
  CHECK(pipe["quat"][0].get<double>() == Approx(std::sqrt(0.5)));
  CHECK(pipe["quat"][2].get<double>() == Approx(std::sqrt(0.5)));
}
