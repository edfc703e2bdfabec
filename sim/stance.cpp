#include "sim/stance.h"

namespace locomod::sim {

std::vector<Eigen::Isometry3d> link_poses(const UrdfModel& urdf, const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> poses(urdf.links.size(), Eigen::Isometry3d::Identity());
  for (size_t i = 1; i < urdf.links.size(); ++i) {
    const UrdfLink& l = urdf.links[i];
    poses[i] = poses[l.parent] * l.parent_to_joint;
    if (l.revolute) poses[i].rotate(Eigen::AngleAxisd(q[i], l.axis.normalized()));
  }
  return poses;
}

BodyExtent body_extent(const UrdfModel& urdf, const std::vector<Eigen::Isometry3d>& poses) {
  BodyExtent e;
  e.min = Eigen::Vector3d::Constant(1e300);
  e.max = Eigen::Vector3d::Constant(-1e300);
  for (size_t link = 0; link < urdf.links.size(); ++link)
    for (const UrdfShape& s : urdf.links[link].shapes)
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3d d = Eigen::Vector3d::Unit(axis);
        e.max[axis] = std::max(e.max[axis], farthest_point(s, poses[link] * s.origin, d)[axis]);
        e.min[axis] = std::min(e.min[axis], farthest_point(s, poses[link] * s.origin, -d)[axis]);
      }
  return e;
}

int lowest_shape(const UrdfModel& urdf, const std::vector<Eigen::Isometry3d>& poses, int link) {
  int best = -1;
  double lowest = 1e300;
  const std::vector<UrdfShape>& shapes = urdf.links[link].shapes;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const double z = lowest_point(shapes[i], poses[link] * shapes[i].origin).z();
    if (z < lowest - 1e-9) {
      lowest = z;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace locomod::sim
