#include <catch2/catch.hpp>
#include <cmath>

#include "core/home.h"
#include "sim/robot_config.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

TEST_CASE("robots/morf.json reads legs, signs, clamps, servo and sensor settings", "[robot_config]") {
  const RobotConfig c = read_robot_config(locomod_home() + "/robots/morf.json");
  CHECK(c.name == "morf");
  CHECK(c.legs[3].joints[0] == "BC3");
  CHECK(c.legs[3].signs[0] == -1);
  CHECK(c.legs[0].clamps[0][0] == Approx(-110 * M_PI / 180));
  CHECK(c.legs[5].clamps[2][0] == Approx(-175 * M_PI / 180));
  CHECK(c.servo.max_speed == Approx(1.8));
  CHECK(c.optic.cutoff == Approx(0.115));
  CHECK(c.optic.forward_of_down == Approx(30 * M_PI / 180));
  CHECK(c.physics.rate_hz / c.physics.controller_rate_hz == Approx(4));
}

TEST_CASE("a bad robot file fails naming the file and the field", "[robot_config]") {
  SECTION("bad number in the robot file") {
    const std::string json =
        test::edited_robot("bad_torque", "json", "\"max_torque_nm\": 4.0", "\"max_torque_nm\": \"4\"");
    CHECK_THROWS_WITH(read_robot_config(json),
                      Catch::Contains("bad_torque.json") && Catch::Contains("servo.max_torque_nm"));
  }
  SECTION("physics rate not a multiple of the control rate") {
    const std::string json = test::edited_robot("bad_rate", "json", "\"rate_hz\": 240", "\"rate_hz\": 250");
    CHECK_THROWS_WITH(read_robot_config(json), Catch::Contains("physics.rate_hz"));
  }
  SECTION("clamp bounds reversed") {
    const std::string json = test::edited_robot("bad_clamp", "json", "[-60, 130]", "[130, -60]");
    CHECK_THROWS_WITH(read_robot_config(json), Catch::Contains("cf_clamp_deg"));
  }
}
