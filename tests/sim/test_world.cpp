#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <catch2/catch.hpp>

#include "sim/robot_model.h"
#include "sim/world.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

}  // namespace

TEST_CASE("reset_pose places the body and joints, and the colliders follow", "[world]") {
  const RobotModel& robot = robot_model("morf");
  World w(robot, Scene{});
  CHECK(w.substeps() == 4);
  CHECK(w.dt() == Approx(1.0 / 240));
  std::vector<double> q(18, 0.0);
  q[1] = 1.5;
  w.reset_pose(pose(0.3, -0.2, 0.5, 0.7), q);
  CHECK(w.link_pose(0).isApprox(pose(0.3, -0.2, 0.5, 0.7), 1e-6));
  CHECK(w.joint_position(1) == Approx(1.5));
  // CF0 at 1.5 rad: the femur points out, so the knee is about level with the CF axis.
  const Eigen::Vector3d cf = w.link_pose(robot.joint_link[1]).translation();
  const Eigen::Vector3d knee = w.link_pose(robot.joint_link[2]).translation();
  CHECK(std::abs(knee.z() - cf.z()) < 0.01);
  CHECK(w.link_of(w.collider(5)) == 5);
  CHECK(w.link_of(nullptr) == -1);
}

TEST_CASE("a held body stays where it is held, a released one falls", "[world]") {
  World w(robot_model("morf"), Scene{});
  const Eigen::Isometry3d up = pose(0, 0, 1.0, 0);
  w.reset_pose(up, {});
  w.hold_body(up);
  for (int i = 0; i < 240; ++i) w.step();
  CHECK(w.link_pose(0).translation().z() == Approx(1.0).margin(1e-3));
  w.release_body();
  for (int i = 0; i < 60; ++i) w.step();
  CHECK(w.link_pose(0).translation().z() < 0.9);
}

TEST_CASE("a centre-of-mass offset moves the mass, not the body frame", "[world]") {
  World plain(robot_model("morf"), Scene{});
  World shifted(robot_model("morf"), Scene{}, Eigen::Vector3d(0.01, 0, 0));
  plain.reset_pose(pose(0, 0, 1, 0), {});
  shifted.reset_pose(pose(0, 0, 1, 0), {});
  CHECK(shifted.link_pose(0).isApprox(plain.link_pose(0), 1e-6));
  CHECK(shifted.multibody().getBasePos().x() == Approx(plain.multibody().getBasePos().x() + 0.01));
}
