#include <catch2/catch.hpp>

#include "core/robot_layout.h"
#include "core/types.h"

using namespace locomod;

namespace {

RobotLayout quadruped() {
  RobotLayout r;
  r.robot = "quad";
  r.joint_groups = {"HAA", "HFE", "KFE"};
  for (int i = 0; i < 4; ++i) {
    LegLayout leg;
    leg.name = "leg" + std::to_string(i);
    leg.tags.side = i % 2 ? -1 : 1;
    leg.tags.phase = i == 0 || i == 3 ? 0.0 : 0.5;
    r.legs.push_back(leg);
  }
  r.walk_height_m = 0.07;
  r.leg_length_m = 0.26;
  return r;
}

}  // namespace

TEST_CASE("a layout counts its joints and weights and refuses a body a controller cannot drive") {
  RobotLayout r = quadruped();
  CHECK(r.leg_count() == 4);
  CHECK(r.joint_count() == 12);
  CHECK(r.weights_per_set() == 3 * kKernels);
  CHECK_NOTHROW(r.check());
  RobotLayout bad_phase = r;
  bad_phase.legs[2].tags.phase = 1.0;
  CHECK_THROWS_WITH(bad_phase.check(), Catch::Contains("leg 'leg2': phase must be in [0, 1)"));
  RobotLayout bad_side = r;
  bad_side.legs[1].tags.side = 0;
  CHECK_THROWS_WITH(bad_side.check(), Catch::Contains("side must be +1 (left) or -1 (right)"));
  RobotLayout no_joints = r;
  no_joints.joint_groups.clear();
  CHECK_THROWS_WITH(no_joints.check(), Catch::Contains("a leg has no joints"));
  RobotLayout no_legs = r;
  no_legs.legs.clear();
  CHECK_THROWS_WITH(no_legs.check(), Catch::Contains("0 legs"));
}

TEST_CASE("the plugin ABI's view of a layout carries its tags and sizes") {
  const RobotLayout r = quadruped();
  const RobotView view(r);
  const LocomodRobot* robot = view.get();
  REQUIRE(robot->leg_count == 4);
  CHECK(robot->legs[1].side == -1);
  CHECK(robot->legs[1].phase == 0.5);
  CHECK(robot->walk_height_m == 0.07);
  CHECK(robot->leg_length_m == 0.26);
  CHECK(view.name() == "quad");
}
