#include <catch2/catch.hpp>

#include "sim/robot_model.h"
#include "sim/stance.h"

using namespace locomod;

TEST_CASE("stance: forward kinematics puts the root at the origin and measures the body from its shapes") {
  const sim::RobotModel& quad = sim::robot_model("quad");
  const std::vector<double> zeros(quad.urdf.links.size(), 0.0);
  const std::vector<Eigen::Isometry3d> poses = sim::link_poses(quad.urdf, zeros);
  REQUIRE(poses.size() == quad.urdf.links.size());
  CHECK(poses[0].isApprox(Eigen::Isometry3d::Identity()));
  const sim::BodyExtent flat = sim::body_extent(quad.urdf, poses);
  CHECK(flat.width() > 0);
  CHECK(flat.height() > 0);
  CHECK(flat.min.y() == Approx(-flat.max.y()).margin(1e-9));  // a left-right symmetric robot
  // A foot's lowest shape is the one the robot file's foot names, in the stance and at zero.
  for (int leg = 0; leg < quad.leg_count(); ++leg)
    CHECK(sim::lowest_shape(quad.urdf, poses, quad.foot_link[leg]) >= 0);
}
