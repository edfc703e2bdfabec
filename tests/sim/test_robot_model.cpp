#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "core/home.h"
#include "sim/robot_model.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

TEST_CASE("MORF loads with 18 joints in controller order, mirrored BC on the right", "[robot]") {
  const RobotModel& m = robot_model("morf");
  CHECK(&m == &robot_model("morf"));  // cached
  CHECK(m.total_mass == Approx(4.2).epsilon(0.01));
  CHECK(m.joint_count() == 18);
  CHECK(m.urdf.links[m.joint_link[0]].joint == "BC0");
  CHECK(m.urdf.links[m.joint_link[17]].joint == "FT5");
  CHECK(m.joint_sign[0] == 1);
  CHECK(m.joint_sign[9] == -1);  // BC3
  CHECK(m.joint_sign[10] == 1);  // CF3
  CHECK(m.urdf.links[m.foot_link[2]].name == "tibia2");
  CHECK(m.urdf.links[m.foot_link[2]].shapes[m.foot_shape[2]].name == "foot");
}

TEST_CASE("MORF's declared sizes are what its rewards and scenes were tuned with", "[robot]") {
  const RobotModel& m = robot_model("morf");
  CHECK(m.layout.walk_height_m == 0.07);
  CHECK(m.layout.width_m == 0.37);
  CHECK(m.layout.height_m == 0.16);
  CHECK(m.head_x == 0.21);
  CHECK(m.optic_cutoff == 0.115);
  CHECK(m.scene_variables().at("robot_head_x") == 0.21);
  // Measured from the stance by kinematics alone.
  CHECK(m.stance.standing_height == Approx(0.059).margin(0.002));
  CHECK(m.stance.head_x == Approx(0.24));
  CHECK(m.layout.leg_length_m == Approx(0.25).margin(0.01));
  CHECK(m.layout.legs[0].tags.hip_x_m == Approx(0.14));
  CHECK(m.layout.legs[4].tags.side == -1);
}

TEST_CASE("targets become sim joint positions: sign, then zero, then clamp", "[robot]") {
  const RobotModel& m = robot_model("morf");
  JointTargets t(18, 0.0);
  const double deg = M_PI / 180;
  t[0] = -0.5;   // BC0 forward, inside [-110, 22]
  t[3] = 0.5;    // BC1 beyond 22 deg
  t[9] = -0.5;   // BC3: controller forward -> sim +0.5
  t[12] = -0.5;  // BC4 -> +0.5, beyond 22 deg
  t[1] = 3.0;    // CF beyond 130 deg
  t[2] = 0.2;    // FT above 0
  std::vector<double> q;
  m.to_sim(t, q);
  CHECK(q[0] == Approx(-0.5));
  CHECK(q[3] == Approx(22 * deg));
  CHECK(q[9] == Approx(0.5));
  CHECK(q[12] == Approx(22 * deg));
  CHECK(q[1] == Approx(130 * deg));
  CHECK(q[2] == Approx(0));
  CHECK(m.to_controller(9, q[9]) == Approx(-0.5));

  // A femur whose URDF zero is horizontal: zero 90 deg makes controller 0 hang it down.
  const RobotModel& hexa = robot_model("hexa");
  JointTargets h(hexa.joint_count(), 0.0);
  hexa.to_sim(h, q);
  CHECK(q[1] == Approx(90 * deg));
  CHECK(hexa.to_controller(1, q[1]) == Approx(0).margin(1e-12));
}

TEST_CASE("an unnamed foot is the foot link's lowest shape in the stance", "[robot]") {
  const RobotModel& quad = robot_model("quad");
  REQUIRE(quad.leg_count() == 4);
  for (int leg = 0; leg < 4; ++leg) {
    const UrdfShape& s = quad.urdf.links[quad.foot_link[leg]].shapes[quad.foot_shape[leg]];
    CHECK(s.type == UrdfShape::Type::Sphere);  // the toe, not the shank it sits on
  }
  CHECK(quad.layout.legs[1].tags.phase == 0.5);
  CHECK(quad.layout.walk_height_m == Approx(1.2 * quad.stance.standing_height));
  CHECK(quad.optic_cutoff == Approx(0.95 * quad.stance.optic_range));
  CHECK(quad.head_x == Approx(quad.stance.head_x));
}

TEST_CASE("a robot file naming a missing joint, link or collision fails naming both files", "[robot]") {
  SECTION("missing joint") {
    const std::string json = test::edited_robot("no_ft3", "urdf", "<joint name=\"FT3\"", "<joint name=\"FT3x\"");
    CHECK_THROWS_WITH(load_robot_model(json), Catch::Contains("no_ft3.json") && Catch::Contains("no_ft3.urdf") &&
                                                  Catch::Contains("joint 'FT3'") &&
                                                  Catch::Contains("legs[3].joints[2].urdf"));
  }
  SECTION("missing foot link") {
    const std::string json =
        test::edited_robot("no_foot", "json", "\"foot\": {\"link\": \"tibia4\"", "\"foot\": {\"link\": \"toe4\"");
    CHECK_THROWS_WITH(load_robot_model(json), Catch::Contains("legs[4].foot.link") && Catch::Contains("toe4"));
  }
  SECTION("foot link without a collision shape") {
    const std::string json = test::edited_robot(
        "bare_foot", {test::RobotEdit{"json", "\"foot\": {\"link\": \"tibia1\", \"collision\": \"foot\"}", "\"foot\": {\"link\": \"bare\"}"},
                      test::RobotEdit{"urdf", "</robot>", "<link name=\"bare\"><inertial><mass value=\"0.01\"/><inertia ixx=\"1e-6\" "
                                           "ixy=\"0\" ixz=\"0\" iyy=\"1e-6\" iyz=\"0\" izz=\"1e-6\"/></inertial></link>"
                                           "<joint name=\"bare_j\" type=\"fixed\"><parent link=\"tibia1\"/>"
                                           "<child link=\"bare\"/><axis xyz=\"0 0 1\"/></joint></robot>"}});
    CHECK_THROWS_WITH(load_robot_model(json), Catch::Contains("bare_foot.json") && Catch::Contains("legs[1].foot.link") &&
                                                  Catch::Contains("no collision shape"));
  }
  SECTION("named foot collision absent") {
    const std::string json = test::edited_robot("no_toe", "json", "\"foot\": {\"link\": \"tibia5\", \"collision\": \"foot\"}",
                                                "\"foot\": {\"link\": \"tibia5\", \"collision\": \"toe\"}");
    CHECK_THROWS_WITH(load_robot_model(json), Catch::Contains("legs[5].foot.collision") && Catch::Contains("'toe'"));
  }
  SECTION("a joint used twice") {
    const std::string json = test::edited_robot("twice", "json", "{\"urdf\": \"CF4\"", "{\"urdf\": \"CF3\"");
    CHECK_THROWS_WITH(load_robot_model(json), Catch::Contains("legs[4].joints[1].urdf") && Catch::Contains("already used"));
  }
}

TEST_CASE("a frame root (base_footprint) changes none of the sizes measured from the stance", "[robot]") {
  const std::string json = test::edited_robot(
      "footprint",
      {test::RobotEdit{"urdf", "<link name=\"torso\">",
                       "<link name=\"base_footprint\"/><joint name=\"fp\" type=\"fixed\"><parent link=\"base_footprint\"/>"
                       "<child link=\"torso\"/><origin xyz=\"0 0 0.1\"/></joint><link name=\"torso\">"},
       test::RobotEdit{"json", "\"base_link\": \"torso\"", "\"base_link\": \"base_footprint\""}},
      "hexa");
  const RobotModel framed = load_robot_model(json);
  const RobotModel& hexa = robot_model("hexa");
  CHECK(framed.stance.standing_height == Approx(hexa.stance.standing_height).margin(1e-9));
  CHECK(framed.stance.head_x == Approx(hexa.stance.head_x).margin(1e-9));
  CHECK(framed.stance.body_length == Approx(hexa.stance.body_length).margin(1e-9));
  CHECK(framed.optic_cutoff == Approx(hexa.optic_cutoff).margin(1e-9));
  CHECK(framed.layout.walk_height_m == Approx(hexa.layout.walk_height_m).margin(1e-9));
}
