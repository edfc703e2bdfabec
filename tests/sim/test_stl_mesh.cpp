#include <catch2/catch.hpp>

#include <cstdint>
#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>

#include "sim/stl_mesh.h"

using namespace locomod::sim;

namespace {

std::string path_of(const std::string& name) { return std::string(LOCOMOD_TEST_BINARY_DIR) + "/" + name; }

/// A binary STL of the given triangles (normals zero).
std::string binary_stl(const std::string& name, const std::vector<std::array<float, 9>>& triangles) {
  std::string data(80, ' ');
  const uint32_t n = static_cast<uint32_t>(triangles.size());
  data.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : triangles) {
    data.append(12, '\0');
    data.append(reinterpret_cast<const char*>(t.data()), 36);
    data.append(2, '\0');
  }
  std::ofstream(path_of(name), std::ios::binary) << data;
  return path_of(name);
}

}  // namespace

TEST_CASE("an STL file gives its distinct vertices, binary or ASCII", "[stl_mesh]") {
  const std::string bin = binary_stl("two.stl", {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 2}});
  const auto v = read_stl_vertices(bin);
  CHECK(v.size() == 4);  // the shared edge counted once
  CHECK(std::count_if(v.begin(), v.end(), [](const Eigen::Vector3d& p) { return p.z() == 2.0; }) == 1);
  std::ofstream(path_of("one.stl")) << "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                                       "   vertex 1 0 0\n   vertex 0 0.5 0\n  endloop\n endfacet\nendsolid t\n";
  CHECK(read_stl_vertices(path_of("one.stl")).size() == 3);
}

TEST_CASE("a file that is no STL mesh fails naming it", "[stl_mesh]") {
  std::ofstream(path_of("empty.stl")) << "solid nothing\nendsolid nothing\n";
  CHECK_THROWS_WITH(read_stl_vertices(path_of("empty.stl")), Catch::Contains("empty.stl") && Catch::Contains("not an STL"));
  CHECK_THROWS_WITH(read_stl_vertices(path_of("absent.stl")), Catch::Contains("absent.stl") && Catch::Contains("cannot open"));
}
