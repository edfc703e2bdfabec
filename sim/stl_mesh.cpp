#include "sim/stl_mesh.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace locomod::sim {
namespace {

constexpr size_t kHeader = 80, kTriangle = 50;  // binary STL: header, count, 50 bytes a triangle

std::vector<Eigen::Vector3d> binary_vertices(const std::string& data) {
  uint32_t count = 0;
  std::memcpy(&count, data.data() + kHeader, 4);
  std::vector<Eigen::Vector3d> out;
  for (uint32_t t = 0; t < count; ++t)
    for (int v = 0; v < 3; ++v) {
      float xyz[3];
      std::memcpy(xyz, data.data() + kHeader + 4 + t * kTriangle + 12 + 12 * v, sizeof xyz);
      out.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  return out;
}

std::vector<Eigen::Vector3d> ascii_vertices(const std::string& data) {
  std::istringstream in(data);
  std::vector<Eigen::Vector3d> out;
  std::string word;
  while (in >> word)
    if (word == "vertex") {
      Eigen::Vector3d v;
      if (!(in >> v.x() >> v.y() >> v.z())) break;
      out.push_back(v);
    }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> read_stl_vertices(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open the mesh");
  const std::string data((std::istreambuf_iterator<char>(file)), {});
  uint32_t count = 0;
  if (data.size() >= kHeader + 4) std::memcpy(&count, data.data() + kHeader, 4);
  // A binary file's size is fixed by its triangle count; an ASCII one starts with "solid".
  const bool binary = data.size() >= kHeader + 4 && data.size() == kHeader + 4 + size_t(count) * kTriangle;
  std::vector<Eigen::Vector3d> v = binary ? binary_vertices(data) : ascii_vertices(data);
  if (v.empty()) throw std::runtime_error(path + ": not an STL mesh with triangles");
  for (const Eigen::Vector3d& p : v)
    if (!p.allFinite()) throw std::runtime_error(path + ": a vertex is not finite");
  std::sort(v.begin(), v.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace locomod::sim
