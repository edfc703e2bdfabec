// A URDF read into plain data in the order a btMultiBody needs (parents before children),
// with inertias diagonalised. Nothing here knows Bullet.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace locomod::sim {

/// One collision shape of a link: a primitive, or an STL mesh taken as its convex hull (urdfdom
/// has no capsule; other mesh formats are refused).
struct UrdfShape {
  enum class Type { Box, Cylinder, Sphere, Hull };
  Type type = Type::Box;
  std::string name;               // the collision element's name attribute ("" when unnamed)
  Eigen::Vector3d size{0, 0, 0};  // box: full extents; cylinder: radius, length, 0 (axis z); sphere: radius, 0, 0;
                                  // hull: the extents of its points' bounding box
  std::vector<Eigen::Vector3d> points;  // hull: the mesh's vertices, scaled, in the shape frame
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
};

/// The point of `shape` placed at `shape_in_world` (the link's world pose times shape.origin)
/// farthest along the unit vector `direction`. For a face square to it, the face's centre.
Eigen::Vector3d farthest_point(const UrdfShape& shape, const Eigen::Isometry3d& shape_in_world,
                               const Eigen::Vector3d& direction);
/// The lowest point (smallest world z): farthest_point() straight down.
Eigen::Vector3d lowest_point(const UrdfShape& shape, const Eigen::Isometry3d& shape_in_world);

/// One link and the joint that attaches it to its parent (none for the root).
struct UrdfLink {
  std::string name;
  double mass = 0;
  Eigen::Vector3d inertia{0, 0, 0};  // principal moments
  /// Link frame -> centre-of-mass frame whose axes are the principal axes.
  Eigen::Isometry3d com = Eigen::Isometry3d::Identity();
  std::vector<UrdfShape> shapes;

  int parent = -1;                                                    // index into UrdfModel::links, -1 for the root
  std::string joint;                                                  // name of the joint to the parent
  bool revolute = false;                                              // false: fixed
  Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();  // parent link frame -> this link frame at q = 0
  Eigen::Vector3d axis{0, 0, 1};                                      // in this link's frame
  /// The joint's URDF limits (rad); unbounded for a continuous joint.
  std::array<double, 2> limit{-INFINITY, INFINITY};
  double effort = 0, velocity = 0;  // the URDF's limits (N m, rad/s), 0 when not given
};

/// A robot's kinematic tree; links[0] is the root, every parent index is below its child's.
struct UrdfModel {
  std::string path;
  std::vector<UrdfLink> links;

  /// Index of the link, -1 when absent.
  int link_index(const std::string& name) const;
  /// Index of the link the named joint attaches, -1 when absent.
  int joint_link_index(const std::string& joint) const;
};

/// Parses and checks a URDF. Throws std::runtime_error naming the file and the element
/// ("robots/morf.urdf: link 'tibia3' collision 'foot': mesh 'foot.stl' not found", or
/// urdfdom's own complaint about a malformed number).
UrdfModel read_urdf(const std::string& path);

}  // namespace locomod::sim
