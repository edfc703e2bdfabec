#include <catch2/catch.hpp>
#include <cmath>

#include "core/home.h"
#include "sim/robot_config.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

TEST_CASE("robots/morf.json reads legs, tags, phases, joints, servo and sensor settings", "[robot_config]") {
  const RobotConfig c = read_robot_config(locomod_home() + "/robots/morf.json");
  CHECK(c.name == "morf");
  CHECK(c.joint_groups == std::vector<std::string>{"BC", "CF", "FT"});
  REQUIRE(c.legs.size() == 6);
  CHECK(c.legs[3].joints[0].urdf == "BC3");
  CHECK(c.legs[3].joints[0].sign == -1);
  CHECK(c.legs[3].side == -1);
  CHECK(c.legs[3].position == LOCOMOD_LEG_FRONT);
  CHECK(c.legs[3].phase == 0.5);
  CHECK(c.legs[4].phase == 0.0);
  CHECK(c.legs[0].joints[0].clamp[0] == Approx(-110 * M_PI / 180));
  CHECK(c.legs[5].joints[2].clamp[0] == Approx(-175 * M_PI / 180));
  CHECK(c.legs[5].joints[2].zero == 0.0);
  CHECK(c.legs[1].foot.collision == "foot");
  CHECK(c.stance == std::vector<double>{0, 0.35, -0.04});
  CHECK(c.sizes.walk_height == 0.07);
  CHECK(c.servo.max_speed == Approx(1.8));
  CHECK(c.servo.velocity_filter == 0);  // not in the file: the damping sees the raw velocity
  CHECK(c.optic.cutoff == 0.115);
  CHECK(c.optic.forward_of_down == Approx(30 * M_PI / 180));
  CHECK(c.physics.rate_hz / c.physics.controller_rate_hz == Approx(4));
}

TEST_CASE("a robot file's deploy section is kept as written, for the deploy room", "[robot_config]") {
  const std::string json = test::edited_robot(
      "r_deploy", {test::RobotEdit{"json", "\"base_link\": \"body\",",
                                   "\"base_link\": \"body\", \"deploy\": {\"topics\": {\"imu\": \"/morf/imu\"}},"}},
      "quad");  // MORF's file has a deploy section of its own
  const RobotConfig c = read_robot_config(json);
  CHECK(c.deploy["topics"]["imu"] == "/morf/imu");
  CHECK(read_robot_config(locomod_home() + "/robots/quad.json").deploy.is_null());
  const std::string list = test::edited_robot(
      "r_deploy_list", {test::RobotEdit{"json", "\"base_link\": \"body\",", "\"base_link\": \"body\", \"deploy\": [],"}},
      "quad");
  CHECK_THROWS_WITH(read_robot_config(list), Catch::Contains("field 'deploy': expected a JSON object"));
}

TEST_CASE("the quadruped leaves its feet and sizes to be found", "[robot_config]") {
  const RobotConfig c = read_robot_config(locomod_home() + "/robots/quad.json");
  CHECK(c.legs.size() == 4);
  CHECK(c.legs[0].foot.collision.empty());
  CHECK_FALSE(c.sizes.walk_height);
  CHECK_FALSE(c.optic.cutoff);
  CHECK(c.gait == "trot");
}

// Each broken file must name the file and the field, so that its author knows what to fix.
TEST_CASE("broken robot files fail naming the file and the field", "[robot_config]") {
  struct Broken {
    const char* tag;
    test::RobotEdit edit;
    const char* field;
    const char* says;
  };
  const std::vector<Broken> cases = {
      {"r_phases", {"json", "[0, 0.5, 0, 0.5, 0, 0.5]", "[0, 0.5, 0, 0.5, 0]"}, "gait.phases", "5 phases for 6 legs"},
      {"r_phase_range", {"json", "[0, 0.5, 0, 0.5, 0, 0.5]", "[0, 0.5, 0, 1.5, 0, 0.5]"}, "gait.phases[3]", "[0, 1)"},
      {"r_side", {"json", "\"side\": \"right\", \"position\": \"middle\"", "\"side\": \"rigth\", \"position\": \"middle\""},
       "legs[4].side", "\"rigth\""},
      {"r_position", {"json", "\"position\": \"hind\"", "\"position\": \"back\""}, "legs[2].position", "\"back\""},
      {"r_unknown", {"json", "\"base_link\": \"body\",", "\"base_link\": \"body\", \"colour\": \"red\","}, "colour",
       "unknown key"},
      {"r_leg_key", {"json", "\"name\": \"hind_left\",", "\"name\": \"hind_left\", \"toes\": 5,"}, "legs[2].toes",
       "unknown key"},
      {"r_joints", {"json", "{\"urdf\": \"CF1\", \"sign\": 1, \"clamp_deg\": [-60, 130]},\n", ""}, "legs[1].joints",
       "expected 3 joints"},
      {"r_sign", {"json", "{\"urdf\": \"CF2\", \"sign\": 1", "{\"urdf\": \"CF2\", \"sign\": 2"}, "legs[2].joints[1].sign",
       "1 or -1"},
      {"r_clamp", {"json", "{\"urdf\": \"FT0\", \"sign\": 1, \"clamp_deg\": [-175, 0]}",
                   "{\"urdf\": \"FT0\", \"sign\": 1, \"clamp_deg\": [0, -175]}"},
       "legs[0].joints[2].clamp_deg", "lower bound"},
      {"r_stance", {"json", "[0, 0.35, -0.04]", "[0, 0.35]"}, "stance_weights", "3 numbers"},
      {"r_version", {"json", "\"version\": 2", "\"version\": 1"}, "version", ""},
      {"r_torque", {"json", "\"max_torque_nm\": 4.0", "\"max_torque_nm\": \"4\""}, "servo.max_torque_nm", ""},
      {"r_rate", {"json", "\"rate_hz\": 240", "\"rate_hz\": 250"}, "physics.rate_hz", "multiple"},
      {"r_optic", {"json", "\"forward_of_down_deg\": 30", "\"forward_of_down_deg\": 95"},
       "sensors.optic.forward_of_down_deg", "point down"},
      {"r_huge_rate", {"json", "\"rate_hz\": 240", "\"rate_hz\": 600000000"}, "physics.rate_hz", "above 20000"},
      {"r_substeps", {"json", "\"rate_hz\": 240", "\"rate_hz\": 12000"}, "physics.rate_hz", "more than 100"},
      {"r_huge_gain", {"json", "\"kp_nm_per_rad\": 60", "\"kp_nm_per_rad\": 1e300"}, "servo.kp_nm_per_rad", "above"},
      {"r_filter", {"json", "\"armature_kg_m2\": 0.005", "\"armature_kg_m2\": 0.005, \"velocity_filter_s\": -0.002"},
       "servo.velocity_filter_s", "outside"},
      {"r_huge_zero", {"json", "\"sign\": 1, \"clamp_deg\": [-175, 0]}", "\"sign\": 1, \"zero_deg\": 1e300, \"clamp_deg\": [-175, 0]}"},
       "legs[0].joints[2].zero_deg", "outside"},
      {"r_huge_clamp", {"json", "\"clamp_deg\": [-175, 0]", "\"clamp_deg\": [-1e300, 0]"}, "legs[0].joints[2].clamp_deg", "beyond"},
      {"r_huge_stance", {"json", "[0, 0.35, -0.04]", "[0, 1e300, -0.04]"}, "stance_weights", "beyond"},
      {"r_huge_mount", {"json", "\"cutoff_m\": 0.115", "\"cutoff_m\": 1e300"},
       "sensors.optic.cutoff_m", "above"},
  };
  for (const Broken& b : cases) {
    const std::string json = test::edited_robot(b.tag, {b.edit});
    INFO(b.tag);
    CHECK_THROWS_WITH(read_robot_config(json), Catch::Contains(std::string(b.tag) + ".json") &&
                                                   Catch::Contains("'" + std::string(b.field)) && Catch::Contains(b.says));
  }
}

TEST_CASE("every problem of a robot file is listed, one line each", "[robot_config]") {
  const std::string json = test::edited_robot("r_two", {test::RobotEdit{"json", "\"position\": \"hind\"", "\"position\": \"back\""},
                                                        test::RobotEdit{"json", "\"max_speed_rad_s\": 1.8", "\"max_speed_rad_s\": -1"}});
  try {
    read_robot_config(json);
    FAIL("no error");
  } catch (const RobotFileError& e) {
    REQUIRE(e.problems().size() == 2);
    CHECK_THAT(e.problems()[0], Catch::Contains("legs[2].position"));
    CHECK_THAT(e.problems()[1], Catch::Contains("servo.max_speed_rad_s"));
    CHECK(std::string(e.what()) == e.problems()[0] + "\n" + e.problems()[1]);
  }
}

TEST_CASE("a leg position's word reads back as that position", "[robot_config]") {
  CHECK(std::string(position_name(LOCOMOD_LEG_FRONT)) == "front");
  CHECK(std::string(position_name(LOCOMOD_LEG_MIDDLE)) == "middle");
  CHECK(std::string(position_name(LOCOMOD_LEG_HIND)) == "hind");
  CHECK(std::string(position_name(7)) == "unknown");
}
