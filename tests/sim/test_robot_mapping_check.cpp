#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/robot_mapping_check.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

std::string findings_of(const RobotModel& robot) {
  std::string out;
  for (const MappingFinding& f : check_mapping(robot)) out += (f.error ? "error " : "warning ") + f.line(robot) + "\n";
  return out;
}

int errors_of(const RobotModel& robot) {
  int n = 0;
  for (const MappingFinding& f : check_mapping(robot)) n += f.error;
  return n;
}

std::string findings_of(const std::string& file) { return findings_of(load_robot_model(file)); }

}  // namespace

TEST_CASE("the shipped robots' mappings have no error and no warning", "[robot_mapping_check]") {
  for (const std::string robot : {"morf", "quad", "hexa"}) {
    INFO(robot);
    CHECK(findings_of(robot_model(robot)) == "");
  }
}

TEST_CASE("a foot on another leg's chain is an error naming the foot and the leg it is on", "[robot_mapping_check]") {
  const std::string out = findings_of(test::edited_robot("map-foot", "json", "\"tibia0\"", "\"tibia3\""));
  CHECK_THAT(out, Catch::Contains("error ") && Catch::Contains("field 'legs[0].foot.link': link 'tibia3' is not at the end of "
                                                               "this leg's chain, below joint 'FT0' (it is on legs[3] 'front_right')"));
}

TEST_CASE("a side or position tag that disagrees with where the hip is is an error", "[robot_mapping_check]") {
  const std::string side = findings_of(test::edited_robot(
      "map-side", "json", "\"name\": \"front_left\", \"side\": \"left\"", "\"name\": \"front_left\", \"side\": \"right\""));
  CHECK_THAT(side, Catch::Contains("error ") && Catch::Contains("field 'legs[0].side': tagged right but its hip is at x +0.140, y "
                                                                "+0.020 m (left is +y in the body frame)"));
  const std::string position = findings_of(test::edited_robot(
      "map-position", "json", "\"side\": \"left\", \"position\": \"front\"", "\"side\": \"left\", \"position\": \"hind\""));
  CHECK_THAT(position, Catch::Contains("error ") && Catch::Contains("field 'legs[0].position': tagged hind but its hip is at x +0.140"));
}

TEST_CASE("two joints swapped within a leg are an error naming the leg", "[robot_mapping_check]") {
  const std::string out = findings_of(test::edited_robot(
      "map-swap", {{"json", "\"urdf\": \"CF0\"", "\"urdf\": \"XX\""}, {"json", "\"urdf\": \"FT0\"", "\"urdf\": \"CF0\""},
                   {"json", "\"urdf\": \"XX\"", "\"urdf\": \"FT0\""}}));
  CHECK_THAT(out, Catch::Contains("error ") && Catch::Contains("field 'legs[0].joints': from the body out its joints are groups "
                                                               "BC, FT, CF where the other legs' are BC, CF, FT: two joints swapped?"));
}

TEST_CASE("a left/right mix-up in signs is an error: the same weight would move mirrored legs apart", "[robot_mapping_check]") {
  const std::string out = findings_of(test::edited_robot("map-sign", "json", "{\"urdf\": \"BC3\", \"sign\": -1",
                                                         "{\"urdf\": \"BC3\", \"sign\": 1"));
  CHECK_THAT(out, Catch::Contains("error ") &&
                      Catch::Contains("field 'legs[3].joints[0].sign': joint 'BC3' turns the opposite way to its mirror joint "
                                      "'BC0' of legs[0] 'front_left'"));
  const std::string femur = findings_of(test::edited_robot(
      "map-sign-femur", {{"json", "{\"urdf\": \"rf_femur\", \"sign\": 1", "{\"urdf\": \"rf_femur\", \"sign\": -1"}}, "quad"));
  CHECK_THAT(femur, Catch::Contains("error ") && Catch::Contains("field 'legs[1].joints[1].sign': joint 'rf_femur'"));
}

TEST_CASE("a stance beyond the clamps is a warning naming the stance weight and the clamp", "[robot_mapping_check]") {
  const RobotModel robot = load_robot_model(
      test::edited_robot("map-clamped", "json", "\"stance_weights\": [0, 0.35, -0.04]", "\"stance_weights\": [0, 0.45, -0.04]"));
  const std::string out = findings_of(robot);
  CHECK(errors_of(robot) == 0);
  CHECK_THAT(out, Catch::Contains("warning ") &&
                      Catch::Contains("field 'stance_weights[1]': puts joint 'CF0' at 160.8 deg, beyond its clamp [-60.0, 130.0] "
                                      "deg (legs[0].joints[1].clamp_deg): it stands clamped"));
}

TEST_CASE("a clamp beyond the URDF's limits is a warning", "[robot_mapping_check]") {
  const std::string out = findings_of(test::edited_robot("map-limit", "json", "\"clamp_deg\": [-110, 22]", "\"clamp_deg\": [-130, 22]"));
  CHECK_THAT(out, Catch::Contains("warning ") && Catch::Contains("field 'legs[0].joints[0].clamp_deg': [-130.0, 22.0] deg reaches "
                                                                 "beyond joint 'BC0''s URDF limits [-120.0, 120.0] deg"));
}

TEST_CASE("a foot that does not reach the ground in the stance is a warning naming the leg", "[robot_mapping_check]") {
  const std::string out = findings_of(
      test::edited_robot("map-lifted", "json", "{\"urdf\": \"FT4\", \"sign\": 1,", "{\"urdf\": \"FT4\", \"sign\": 1, \"zero_deg\": -60,"));
  CHECK_THAT(out, Catch::Contains("warning ") && Catch::Contains("field 'legs[4].foot': the foot is ") &&
                      Catch::Contains("it does not reach the ground"));
}

TEST_CASE("a body too low in the stance, or on the ground, is a warning with the clearance", "[robot_mapping_check]") {
  // The tibiae a little more folded than MORF's: the body hangs 7 mm above the ground, then touches it.
  const std::string low = findings_of(test::edited_robot("map-low", "json", "\"stance_weights\": [0, 0.35, -0.04]",
                                                         "\"stance_weights\": [0, 0.35, -0.06]"));
  CHECK_THAT(low, Catch::Contains("warning ") &&
                      Catch::Contains("field 'stance_weights': the body is 0.007 m above the ground in the stance, under 0.05 "
                                      "of the leg length (0.250 m): too low to step"));
  const std::string down = findings_of(test::edited_robot("map-down", "json", "\"stance_weights\": [0, 0.35, -0.04]",
                                                          "\"stance_weights\": [0, 0.35, -0.1]"));
  CHECK_THAT(down, Catch::Contains("warning ") &&
                       Catch::Contains("field 'stance_weights': link 'body' is 0.021 m below the lowest foot in the stance: it "
                                       "touches the ground, not the feet"));
}

TEST_CASE("leg length is measured along each leg's chain whatever the order of the joint groups", "[robot_mapping_check]") {
  // The groups listed knee first: the leg length came out as the hip-knee-foot detour.
  nlohmann::json j;
  std::ifstream(locomod_home() + "/robots/quad.json") >> j;
  j["urdf"] = locomod_home() + "/robots/quad.urdf";
  j["joint_groups"] = {"FT", "BC", "CF"};
  j["stance_weights"] = {-0.04, 0, 0.35};
  for (auto& leg : j["legs"]) leg["joints"] = {leg["joints"][2], leg["joints"][0], leg["joints"][1]};
  const std::string file = std::string(LOCOMOD_TEST_BINARY_DIR) + "/map-order.json";
  std::ofstream(file) << j.dump();
  const RobotModel reordered = load_robot_model(file);
  const RobotModel& quad = robot_model("quad");
  CHECK(reordered.layout.leg_length_m == Approx(quad.layout.leg_length_m).epsilon(1e-12));
  for (int leg = 0; leg < quad.leg_count(); ++leg)
    CHECK(reordered.layout.legs[leg].tags.hip_x_m == Approx(quad.layout.legs[leg].tags.hip_x_m));
  CHECK(findings_of(reordered) == "");
}
