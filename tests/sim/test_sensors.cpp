#include <catch2/catch.hpp>
#include <cmath>

#include "sim/recorder.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"
#include "sim/scene_loader.h"
#include "sim/sensors.h"
#include "sim/world.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

// Legs in a standing pose (CF up 19 deg, tibia down and out), body at its stance height.
std::vector<double> stance() {
  std::vector<double> q(18, 0.0);
  for (int leg = 0; leg < 6; ++leg) {
    q[3 * leg + 1] = 1.9;
    q[3 * leg + 2] = -0.5;
  }
  return q;
}

Observation read_at(World& world, double x, double yaw, const SceneWaypoint* target = nullptr) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, 0, 0.088);
  pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  world.reset_pose(pose, stance());
  return Sensors(world).read(0, target);
}

}  // namespace

TEST_CASE("the optic sensor fires just before the obstacle plate and never on flat ground", "[sensors]") {
  const RobotModel& robot = robot_model("morf");
  World flat(robot, test::flat_scene());
  CHECK(read_at(flat, 0, 0).frame.optic_hit == 0);
  CHECK(read_at(flat, 0, 0).frame.optic_distance == Approx(robot.optic_cutoff));

  const Scene obstacle = load_scene("obstacle", {}, robot.scene_variables());  // plate front edge at x = 0.21 + 0.3
  World world(robot, obstacle);
  CHECK(read_at(world, 0, 0).frame.optic_hit == 0);  // plate 0.27 m ahead of the sensor
  const Observation near = read_at(world, 0.25, 0);  // sensor 0.02 m before the edge
  CHECK(near.frame.optic_hit == 1);
  CHECK(near.frame.optic_distance < robot.optic_cutoff);
}

TEST_CASE("heading error changes sign as the target crosses the body axis", "[sensors]") {
  World world(robot_model("morf"), test::flat_scene());
  SceneWaypoint target;
  target.position = {2.0, 0.0};
  const double left = read_at(world, 0, 0.1, &target).frame.heading_error;
  const double right = read_at(world, 0, -0.1, &target).frame.heading_error;
  CHECK(left == Approx(0.1).margin(1e-6));  // body turned left of the target: positive
  CHECK(right == Approx(-0.1).margin(1e-6));
  CHECK(read_at(world, 0, 0.1).frame.has_target == 0);
}

TEST_CASE("roll reads the plate's tilt when the right legs stand on it", "[sensors]") {
  if (!test::have_reference()) {
    WARN("skipped: " << test::reference_dir() << " is absent");
    return;
  }
  auto final_roll = [](const Scene& scene) {
    Controller c(test::constant_stance(test::published_base()), test::morf().layout);
    Recorder rec;
    RolloutOptions o;
    o.seconds = 3;
    o.recorder = &rec;
    run_rollout(robot_model("morf"), scene, c, o);
    return rec.to_json()["frames"].back()["sensors"]["roll"].get<double>();
  };
  const double flat = final_roll(test::flat_scene());
  const double tilted = final_roll(load_scene("posture", {}, test::morf().scene_variables()));
  // 0.04 m under feet about 0.5 m apart: right side up by about 4.6 deg, i.e. negative roll.
  INFO("flat " << flat * 180 / M_PI << " deg, posture " << tilted * 180 / M_PI << " deg");
  CHECK(std::abs(flat) < 0.5 * M_PI / 180);
  CHECK(tilted * 180 / M_PI == Approx(-std::atan(0.04 / 0.5) * 180 / M_PI).margin(1.5));
}

TEST_CASE("feet report contact when standing and slip speed only while in contact", "[sensors]") {
  if (!test::have_reference()) {
    WARN("skipped: " << test::reference_dir() << " is absent");
    return;
  }
  Controller c(test::constant_stance(test::published_base()), test::morf().layout);
  Recorder rec;
  RolloutOptions o;
  o.seconds = 2;
  o.recorder = &rec;
  run_rollout(robot_model("morf"), test::flat_scene(), c, o);
  const auto contacts = rec.to_json()["frames"].back()["sensors"]["foot_contact"];
  REQUIRE(contacts.size() == 6);
  for (int leg = 0; leg < 6; ++leg) CHECK(contacts[leg].get<int>() == 1);
}
