#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/deploy/deploy_config.h"
#include "sim/robot_model.h"

using namespace locomod;
using namespace locomod::deploy;

namespace {

sim::RobotConfig with_deploy(const nlohmann::json& section) {
  sim::RobotConfig robot;
  robot.path = "robots/r.json";
  robot.deploy = section;
  return robot;
}

}  // namespace

TEST_CASE("a robot file's deploy section names topics, a joystick mapping and the messages", "[deploy_config]") {
  const DeployConfig d = read_deploy_config(with_deploy(
      {{"topics", {{"imu", "/morf/imu"}}},
       {"joystick", {{"heading_axis", 2}, {"heading_range_deg", 45}, {"buttons", {"", "pause"}}}},
       {"output", "trajectory"}}));
  CHECK(d.path == "robots/r.json");
  CHECK(d.topics.at("imu") == "/morf/imu");
  REQUIRE(d.joystick);
  CHECK(d.joystick->heading_axis == 2);
  CHECK(d.joystick->heading_range == Approx(M_PI / 4));
  CHECK(d.joystick->buttons == std::vector<std::string>{"", "pause"});
  CHECK(d.output == "trajectory");
  CHECK(d.attitude.empty());
  const DeployConfig none = read_deploy_config(with_deploy(nullptr));
  CHECK(none.topics.empty());
  CHECK_FALSE(none.joystick);
}

TEST_CASE("MORF's deploy section reads: odometry attitude, ros_control targets, its joystick", "[deploy_config]") {
  const DeployConfig d = read_deploy_config(sim::robot_model("morf").config);
  CHECK(d.attitude == "odometry");
  CHECK(d.output == "float64_array");
  CHECK(d.topics.at("odometry") == "/camera/odom/sample");
  REQUIRE(d.joystick);
  CHECK(d.joystick->buttons.back() == "toggle-pause");
}

TEST_CASE("a broken deploy section names the file and the field", "[deploy_config]") {
  struct Broken {
    nlohmann::json section;
    const char* field;
    const char* says;
  };
  const std::vector<Broken> cases = {
      {{{"topics", {{"lidar", "x"}}}}, "deploy.topics.lidar", "unknown topic role"},
      {{{"topics", {{"range", "my range"}}}}, "deploy.topics.range", "a topic name is"},
      {{{"joystick", {{"heading_axis", -1}}}}, "deploy.joystick.heading_axis", "negative"},
      {{{"joystick", {{"heading_range_deg", 270}}}}, "deploy.joystick.heading_range_deg", "(0, 180]"},
      {{{"joystick", {{"deadzone", 1}}}}, "deploy.joystick.deadzone", "[0, 1)"},
      {{{"joystick", {{"buttons", {1}}}}}, "deploy.joystick.buttons[0]", "command string"},
      {{{"colour", "red"}}, "deploy.colour", "unknown key"},
  };
  for (const Broken& b : cases) {
    INFO(b.section.dump());
    CHECK_THROWS_WITH(read_deploy_config(with_deploy(b.section)), Catch::Contains("robots/r.json: field '" +
                                                                                    std::string(b.field)) &&
                                                                       Catch::Contains(b.says));
  }
}
