// The vertices of an STL file (binary or ASCII): what a convex collision hull needs of a mesh.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace locomod::sim {

/// Every distinct vertex of the STL file at `path`, in its units. Throws std::runtime_error
/// naming the file when it cannot be read, is not STL, or holds no triangle.
std::vector<Eigen::Vector3d> read_stl_vertices(const std::string& path);

}  // namespace locomod::sim
