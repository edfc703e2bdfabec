#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "sim/robot_model.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

TEST_CASE("MORF loads with 18 joints in controller order, mirrored BC on the right", "[robot]") {
  const RobotModel& m = robot_model("morf");
  CHECK(&m == &robot_model("morf"));  // cached
  CHECK(m.total_mass == Approx(4.2).epsilon(0.01));
  CHECK(m.urdf.links[m.joint_link[0]].joint == "BC0");
  CHECK(m.urdf.links[m.joint_link[17]].joint == "FT5");
  CHECK(m.joint_sign[0] == 1);
  CHECK(m.joint_sign[9] == -1);  // BC3
  CHECK(m.joint_sign[10] == 1);  // CF3
  CHECK(m.urdf.links[m.foot_link[2]].name == "tibia2");
}

TEST_CASE("targets become sim joint positions: BC3-5 negated, then clamped", "[robot]") {
  const RobotModel& m = robot_model("morf");
  JointTargets t{};
  const double deg = M_PI / 180;
  t[0] = -0.5;   // BC0 forward, inside [-110, 22]
  t[3] = 0.5;    // BC1 beyond 22 deg
  t[9] = -0.5;   // BC3: controller forward -> sim +0.5
  t[12] = -0.5;  // BC4 -> +0.5, beyond 22 deg
  t[1] = 3.0;    // CF beyond 130 deg
  t[2] = 0.2;    // FT above 0
  const auto q = m.to_sim(t);
  CHECK(q[0] == Approx(-0.5));
  CHECK(q[3] == Approx(22 * deg));
  CHECK(q[9] == Approx(0.5));
  CHECK(q[12] == Approx(22 * deg));
  CHECK(q[1] == Approx(130 * deg));
  CHECK(q[2] == Approx(0));
}

TEST_CASE("a robot file naming a missing joint, link or collision fails naming both files", "[robot]") {
  SECTION("missing joint") {
    const std::string json = test::edited_robot("no_ft3", "urdf", "<joint name=\"FT3\"", "<joint name=\"FT3x\"");
    CHECK_THROWS_WITH(load_robot_model(json), Catch::Contains("no_ft3.urdf") && Catch::Contains("joint 'FT3'") &&
                                                  Catch::Contains("legs[3].joints[2]"));
  }
  SECTION("missing foot link") {
    const std::string json =
        test::edited_robot("no_foot", "json", "\"foot_link\": \"tibia4\"", "\"foot_link\": \"toe4\"");
    CHECK_THROWS_WITH(load_robot_model(json), Catch::Contains("legs[4].foot_link") && Catch::Contains("toe4"));
  }
}
