#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/controller.h"
#include "robot_init_test_urdfs.h"
#include "sim/robot_init.h"
#include "sim/robot_init_clamps.h"
#include "sim/robot_mapping_check.h"
#include "sim/stance.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

std::string test_dir(const std::string& name) {
  const std::string dir = std::string(LOCOMOD_TEST_BINARY_DIR) + "/robot-init-clamps-" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The robot of `file` standing with group `g` at controller angle `c` on every leg (in the same
// folder, so that its URDF path still holds), with the clamps widened to the URDF's limits.
RobotModel standing_at(const std::string& file, size_t g, double c) {
  nlohmann::json f = nlohmann::json::parse(test::text_of(file));
  f["stance_weights"][g] = c / mean_kernel_sum();
  const RobotModel drafted = load_robot_model(file);
  for (size_t leg = 0; leg < f["legs"].size(); ++leg)
    for (size_t k = 0; k < f["legs"][leg]["joints"].size(); ++k) {
      const auto& lim = drafted.urdf.links[drafted.joint_link[leg * f["joint_groups"].size() + k]].limit;
      f["legs"][leg]["joints"][k]["clamp_deg"] = {lim[0] * 180 / M_PI + 1e-6, lim[1] * 180 / M_PI - 1e-6};
    }
  const std::string moved = file + ".moved.json";
  std::ofstream(moved) << f.dump(2);
  return load_robot_model(moved);
}

// Whether the mapping check finds the body too low, or another link than a foot on the ground.
bool body_down(const RobotModel& robot) {
  for (const MappingFinding& f : check_mapping(robot))
    if (f.field == "stance_weights") return true;
  return false;
}

// The controller angles of leg 0's joint of group `g` at its clamp's two ends.
std::array<double, 2> controller_ends(const RobotModel& m, int g) {
  const double a = m.to_controller(g, m.joint_clamp[g][0]), b = m.to_controller(g, m.joint_clamp[g][1]);
  return {std::min(a, b), std::max(a, b)};
}

}  // namespace

TEST_CASE("robot init's clamps keep the quad's body off the ground where the URDF's limits let it down",
          "[robot_init]") {
  const std::string dir = test_dir("quad");
  const std::string file = dir + "/quad.json";
  init_robot(locomod_home() + "/robots/quad.urdf", file);
  const RobotModel m = load_robot_model(file);
  // The femur lifted to the URDF's limit on every leg (150 deg) sets the body down: what a
  // 40-iteration base learned with the URDF's limits as clamps (docs/results-robots.md).
  CHECK(body_down(standing_at(file, 1, 150 * M_PI / 180)));
  for (int g = 1; g < 3; ++g) {  // CF and FT tilt the leg
    INFO(m.config.joint_groups[g]);
    const auto ends = controller_ends(m, g);
    const double s = mean_kernel_sum() * m.config.stance[g];
    CHECK(ends[0] <= s);
    CHECK(ends[1] >= s);
    CHECK_FALSE(body_down(standing_at(file, g, ends[0])));
    CHECK_FALSE(body_down(standing_at(file, g, ends[1])));
  }
  // The femur's upper end is the last angle that keeps the body clear: 2 deg further it is down.
  CHECK(body_down(standing_at(file, 1, controller_ends(m, 1)[1] + 2 * M_PI / 180)));
}

TEST_CASE("robot init's hip yaw clamps keep each foot half-way from the next foot on its side", "[robot_init]") {
  const std::string dir = test_dir("ring");
  const std::string file = dir + "/ring_hexapod.json";
  init_robot(test::write_ring_hexapod(dir), file);
  const RobotModel m = load_robot_model(file);
  const int groups = static_cast<int>(m.config.joint_groups.size());
  for (int leg = 0; leg < m.leg_count(); ++leg) {
    INFO(m.config.legs[leg].name);
    double gap = 1e300;
    for (int other = 0; other < m.leg_count(); ++other)
      if (other != leg && m.config.legs[other].side == m.config.legs[leg].side)
        gap = std::min(gap, std::abs(m.stance.feet[other].x() - m.stance.feet[leg].x()));
    const int j = leg * groups;
    double farthest = 0;
    for (double end : m.joint_clamp[j]) {
      std::vector<double> q(m.urdf.links.size(), 0.0);
      for (int k = 0; k < m.joint_count(); ++k) q[m.joint_link[k]] = m.stance.joints[k];
      q[m.joint_link[j]] = end;
      const std::vector<Eigen::Isometry3d> poses = link_poses(m.urdf, q);
      const UrdfShape& s = m.urdf.links[m.foot_link[leg]].shapes[m.foot_shape[leg]];
      const double moved = std::abs(lowest_point(s, poses[m.foot_link[leg]] * s.origin).x() - m.stance.feet[leg].x());
      CHECK(moved <= 0.5 * gap + 1e-3);
      farthest = std::max(farthest, moved);
    }
    // Toward its neighbour the foot goes nearly half-way (the other way a front or hind leg may
    // stop sooner, where it points straight ahead or behind).
    CHECK(farthest >= 0.45 * gap);
  }
}

TEST_CASE("robot init's clamps stop a mammal knee where the shank stands straight under it", "[robot_init]") {
  const std::string dir = test_dir("mammal");
  const std::string file = dir + "/mammal.json";
  init_robot(test::write_mammal_quadruped(dir), file);
  const RobotModel m = load_robot_model(file);
  // KFE's end toward the stretched leg is where the body stands highest, the shank vertical
  // (KFE = -HFE in the stance): the knee cannot buckle forward past it.
  const double hfe = mean_kernel_sum() * m.config.stance[1];
  CHECK(std::abs(controller_ends(m, 2)[1] + hfe) <= 1.0 * M_PI / 180);
  CHECK_FALSE(body_down(standing_at(file, 2, controller_ends(m, 2)[0])));
}

TEST_CASE("kinematic_clamps explains each joint group", "[robot_init]") {
  const std::string dir = test_dir("notes");
  init_robot(locomod_home() + "/robots/morf.urdf", dir + "/morf.json");
  const KinematicClamps c = kinematic_clamps(load_robot_model(dir + "/morf.json"));
  REQUIRE(c.notes.size() == 3);
  CHECK_THAT(c.notes[0], Catch::StartsWith("BC: each foot at most half-way"));
  CHECK_THAT(c.notes[1], Catch::StartsWith("CF: controller") && Catch::Contains("within 0.05 leg of the ground"));
}
