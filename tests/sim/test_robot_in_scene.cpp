#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "sim/robot_in_scene.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

TEST_CASE("a robot placed in its stance stands on the ground, held until the hold time", "[robot_in_scene]") {
  const RobotModel& robot = test::morf();
  const Scene scene = test::flat_scene();
  RobotInScene r(robot, scene, Eigen::Vector3d::Zero());
  const Eigen::Vector3d hanging = r.hang();
  CHECK(hanging.x() == Approx(scene.start_position[0]));
  CHECK(r.read_hanging(nullptr).frame.time_s == 0);
  r.place(robot.stance.joints);
  const double placed_z = r.read(0, nullptr).frame.position[2];
  for (int step = 0; step < 30; ++step) REQUIRE(r.advance(step * r.control_dt(), robot.stance.joints, 1.0) == "");
  CHECK(r.read(0.5, nullptr).frame.position[2] == Approx(placed_z).margin(5e-4));  // still held (re-posed each physics step)
  for (int step = 30; step < 120; ++step) REQUIRE(r.advance(step * r.control_dt(), robot.stance.joints, 1.0) == "");
  const SensorFrame f = r.read(2.0, nullptr).frame;
  CHECK(std::abs(f.roll) < 0.05);
  CHECK(std::abs(f.pitch) < 0.05);
  CHECK(f.position[2] < placed_z - 1e-3);  // released: it settled onto its feet
}

TEST_CASE("non-finite joint targets end in a reported blow-up, not a crash", "[robot_in_scene]") {
  const RobotModel& robot = test::morf();
  const Scene scene = test::flat_scene();
  RobotInScene r(robot, scene, Eigen::Vector3d::Zero());
  r.hang();
  r.place(robot.stance.joints);
  std::vector<double> q = robot.stance.joints;
  q[1] = std::numeric_limits<double>::quiet_NaN();
  std::string failure;
  for (int step = 0; step < 60 && failure.empty(); ++step) failure = r.advance(step * r.control_dt(), q, 0.0);
  CHECK(failure.find("physics blew up") != std::string::npos);
}
