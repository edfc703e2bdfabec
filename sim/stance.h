// A robot's body measured in a pose by forward kinematics of its URDF alone (no physics): how
// high it stands, how wide and tall it is, how long its legs are. Robots that do not declare
// their sizes get them from here, and `locomod robot check` prints them.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "sim/urdf_model.h"

namespace locomod::sim {

/// World poses of every link's frame with the root at the origin and joint positions q (one
/// per link, URDF convention, rad; fixed links ignore theirs).
std::vector<Eigen::Isometry3d> link_poses(const UrdfModel& urdf, const std::vector<double>& q);

/// The robot's extent in a pose, with the root link frame at the origin.
struct BodyExtent {
  Eigen::Vector3d min{0, 0, 0}, max{0, 0, 0};  // over every collision shape
  double width() const { return max.y() - min.y(); }
  double height() const { return max.z() - min.z(); }
};
BodyExtent body_extent(const UrdfModel& urdf, const std::vector<Eigen::Isometry3d>& poses);

/// Index of the shape of `link` whose lowest point is lowest in `poses`, -1 when it has none.
int lowest_shape(const UrdfModel& urdf, const std::vector<Eigen::Isometry3d>& poses, int link);

}  // namespace locomod::sim
