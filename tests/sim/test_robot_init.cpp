#include <catch2/catch.hpp>

#include <filesystem>

#include "robot_init_test_urdfs.h"
#include "sim/robot_check.h"
#include "sim/robot_init.h"
#include "sim/robot_mapping_check.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

std::string test_dir(const std::string& name) {
  const std::string dir = std::string(LOCOMOD_TEST_BINARY_DIR) + "/robot-init-" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string findings_of(const RobotModel& robot) {
  std::string out;
  for (const MappingFinding& f : check_mapping(robot)) out += f.line(robot) + "\n";
  return out;
}

}  // namespace

TEST_CASE("robot init on the shipped robots' URDFs drafts their legs, tags, signs and zeros", "[robot_init]") {
  const std::string dir = test_dir("shipped");
  for (const std::string name : {"morf", "quad", "hexa"}) {
    INFO(name);
    const std::string file = dir + "/" + name + ".json";
    init_robot(locomod_home() + "/robots/" + name + ".urdf", file);
    const RobotModel drafted = load_robot_model(file);
    const RobotModel& shipped = robot_model(name);
    REQUIRE(drafted.leg_count() == shipped.leg_count());
    CHECK(drafted.config.joint_groups == shipped.config.joint_groups);
    CHECK(drafted.config.base_link == shipped.config.base_link);
    CHECK(drafted.config.gait == shipped.config.gait);
    for (const LegConfig& want : shipped.config.legs) {
      INFO(want.name);
      const auto got = std::find_if(drafted.config.legs.begin(), drafted.config.legs.end(),
                                    [&](const LegConfig& l) { return l.joints[0].urdf == want.joints[0].urdf; });
      REQUIRE(got != drafted.config.legs.end());
      CHECK(got->name == want.name);
      CHECK(got->side == want.side);
      CHECK(got->position == want.position);
      CHECK(got->foot.link == want.foot.link);
      for (size_t g = 0; g < want.joints.size(); ++g) {
        INFO(want.joints[g].urdf);
        CHECK(got->joints[g].urdf == want.joints[g].urdf);
        CHECK(got->joints[g].sign == want.joints[g].sign);
        CHECK(std::abs(got->joints[g].zero - want.joints[g].zero) * 180 / M_PI <= 1.0);
      }
    }
    // The same stance and a gait of the same kind, and the check passes as the shipped file's does.
    CHECK(drafted.config.stance == shipped.config.stance);
    CHECK(findings_of(drafted) == "");
  }
}

TEST_CASE("robot init's servo rule gives MORF's gains on MORF's URDF", "[robot_init]") {
  const RobotDraft d = draft_robot(locomod_home() + "/robots/morf.urdf", test_dir("servo") + "/morf.json");
  const auto& servo = d.file["servo"];
  CHECK(servo["kp_nm_per_rad"].get<double>() == Approx(60).epsilon(0.05));
  CHECK(servo["kd_nm_s_per_rad"].get<double>() == Approx(0.3).epsilon(0.05));
  CHECK(servo["max_torque_nm"].get<double>() == Approx(4.0).epsilon(0.05));
  // Numbers are written as a person would (5.1, not 5.1000000000000005).
  const std::string dir = test_dir("numbers");
  init_robot(locomod_home() + "/robots/quad.urdf", dir + "/quad.json");
  const std::string text = test::text_of(dir + "/quad.json");
  CHECK_THAT(text, Catch::Contains("\"max_torque_nm\": 5.1,") && !Catch::Contains("00000") && !Catch::Contains("99999"));
}

TEST_CASE("robot init drafts a mammal-style quadruped with STL meshes under package:// that checks clean and stands",
          "[robot_init]") {
  const std::string dir = test_dir("mammal");
  const std::string urdf = test::write_mammal_quadruped(dir);
  const std::string file = dir + "/mammal.json";
  const RobotDraft d = init_robot(urdf, file);
  const RobotModel m = load_robot_model(file);
  CHECK(m.config.joint_groups == std::vector<std::string>{"HAA", "HFE", "KFE"});
  CHECK(m.config.gait == "trot");
  REQUIRE(m.leg_count() == 4);
  CHECK(m.config.legs[0].name == "front_left");
  CHECK(m.config.legs[0].foot.link == "LF_FOOT");
  CHECK(m.config.legs[2].name == "front_right");
  CHECK(m.config.legs[2].joints[0].sign == -1);  // abduction mirrored
  CHECK(m.config.legs[2].joints[1].sign == 1);   // flexion about +y on both sides
  CHECK(m.config.stance[0] == 0);
  CHECK(m.config.stance[1] != 0);
  CHECK(findings_of(m) == "");
  CHECK(stand_test(m, 1.0).stands);
  CHECK(!d.confirm.empty());
}

TEST_CASE("robot init and check take the side of a leg whose hip is on the midline from its foot", "[robot_init]") {
  const std::string dir = test_dir("midline");
  const std::string file = dir + "/mammal.json";
  init_robot(test::write_mammal_quadruped(dir, 0.0), file);
  const RobotModel m = load_robot_model(file);
  REQUIRE(m.leg_count() == 4);
  CHECK(m.config.legs[0].joints[0].urdf == "LF_HAA");
  CHECK(m.config.legs[0].side == 1);
  CHECK(m.config.legs[2].joints[0].urdf == "RF_HAA");
  CHECK(m.config.legs[2].side == -1);
  CHECK(findings_of(m) == "");
}

TEST_CASE("robot init drafts a hexapod with its legs round a circle that checks clean and stands", "[robot_init]") {
  const std::string dir = test_dir("ring");
  const std::string file = dir + "/ring_hexapod.json";
  init_robot(test::write_ring_hexapod(dir), file);
  const RobotModel m = load_robot_model(file);
  CHECK(m.config.joint_groups == std::vector<std::string>{"BC", "CF", "FT"});
  CHECK(m.config.gait == "tripod");
  REQUIRE(m.leg_count() == 6);
  CHECK(m.config.legs[1].name == "middle_left");
  CHECK(m.config.legs[1].joints[0].urdf == "coxa_joint_2");
  CHECK(m.config.legs[0].foot.collision == "tip");
  for (const LegConfig& l : m.config.legs) {
    CHECK(std::abs(l.joints[1].zero * 180 / M_PI - 90) < 1e-9);  // femur straight out at zero: hangs down at 90
    CHECK(std::abs(l.joints[2].zero * 180 / M_PI - 90) < 1e-9);
  }
  CHECK(findings_of(m) == "");
  CHECK(stand_test(m, 1.0).stands);
}

TEST_CASE("robot init puts the sensors on the body, not on a base_footprint root", "[robot_init]") {
  const std::string dir = test_dir("footprint");
  std::string urdf = test::text_of(test::write_ring_hexapod(dir));
  const std::string root = "<link name=\"base_link\">";
  urdf.replace(urdf.find(root), 0,
               "<link name=\"base_footprint\"/><joint name=\"footprint\" type=\"fixed\"><parent link=\"base_footprint\"/>"
               "<child link=\"base_link\"/><origin xyz=\"0 0 0.08\"/></joint>\n");
  std::ofstream(dir + "/footprint.urdf") << urdf;
  init_robot(dir + "/footprint.urdf", dir + "/footprint.json");
  const RobotModel m = load_robot_model(dir + "/footprint.json");
  CHECK(m.config.base_link == "base_footprint");
  CHECK(m.config.imu.link == "base_link");
  CHECK(m.config.optic.mount.link == "base_link");
  CHECK(m.config.optic.mount.xyz[0] == Approx(0.11));
  CHECK(findings_of(m) == "");
}

TEST_CASE("robot init refuses a URDF without legs, naming it", "[robot_init]") {
  const std::string dir = test_dir("legless");
  std::ofstream(dir + "/box.urdf") << "<robot name=\"box\"><link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" "
                                      "ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link></robot>";
  CHECK_THROWS_WITH(draft_robot(dir + "/box.urdf", dir + "/box.json"), Catch::Contains("box.urdf: no legs found"));
}
