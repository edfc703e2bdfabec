// URDFs in the style of public robots, written by the tests that need them: a mammal-style
// quadruped (HAA/HFE/KFE joints, STL meshes under package://, fixed foot links, legs hanging
// straight down at zero) and a hexapod with its legs round a circular body (straight out at zero).
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace locomod::sim::test {

inline std::string inertial(double mass, double i) {
  return "<inertial><mass value=\"" + std::to_string(mass) + "\"/><inertia ixx=\"" + std::to_string(i) +
         "\" ixy=\"0\" ixz=\"0\" iyy=\"" + std::to_string(i) + "\" iyz=\"0\" izz=\"" + std::to_string(i) + "\"/></inertial>";
}

inline std::string xyz(double x, double y, double z) {
  return std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z);
}

/// An ASCII STL box of sides (a, b, c) centred at (0, 0, z).
inline void write_stl_box(const std::string& path, double a, double b, double c, double z) {
  std::ofstream out(path);
  out << "solid box\n";
  const auto v = [&](int i, int axis) {
    const double half[3] = {a / 2, b / 2, c / 2};
    return ((i >> axis) & 1 ? 1 : -1) * half[axis] + (axis == 2 ? z : 0);
  };
  // Two triangles on each face: corners as bit patterns of the three axes.
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& f : faces)
    for (const int* t : {f, f + 1}) {
      const int tri[3] = {f[0], t == f ? f[1] : f[2], t == f ? f[2] : f[3]};
      out << " facet normal 0 0 0\n  outer loop\n";
      for (int k : tri) out << "   vertex " << v(k, 0) << " " << v(k, 1) << " " << v(k, 2) << "\n";
      out << "  endloop\n endfacet\n";
    }
  out << "endsolid box\n";
}

/// dir/mammal_description/{urdf/mammal.urdf, meshes/*.stl}, the HAA joints `hip_y` to the side
/// of the midline; returns the URDF's path.
inline std::string write_mammal_quadruped(const std::string& dir, double hip_y = 0.1) {
  namespace fs = std::filesystem;
  const fs::path package = fs::path(dir) / "mammal_description";
  fs::create_directories(package / "urdf");
  fs::create_directories(package / "meshes");
  write_stl_box((package / "meshes/thigh.stl").string(), 0.04, 0.04, 0.2, -0.1);
  write_stl_box((package / "meshes/shank.stl").string(), 0.03, 0.03, 0.2, -0.1);
  std::string u = "<?xml version=\"1.0\"?>\n<robot name=\"mammal\">\n";
  u += "<link name=\"base\">" + inertial(6.0, 0.05) +
       "<collision><geometry><box size=\"0.5 0.22 0.1\"/></geometry></collision></link>\n";
  for (const std::string leg : {"LF", "RF", "LH", "RH"}) {
    const double x = leg[1] == 'F' ? 0.22 : -0.22, y = leg[0] == 'L' ? hip_y : -hip_y;
    const std::string limit = "<limit lower=\"-2.5\" upper=\"2.5\" effort=\"25\" velocity=\"10\"/>";
    u += "<link name=\"" + leg + "_HIP\">" + inertial(0.4, 5e-4) + "</link>\n";
    u += "<link name=\"" + leg + "_THIGH\">" + inertial(0.6, 2e-3) +
         "<collision><geometry><mesh filename=\"package://mammal_description/meshes/thigh.stl\"/></geometry></collision></link>\n";
    u += "<link name=\"" + leg + "_SHANK\">" + inertial(0.25, 1e-3) +
         "<collision><geometry><mesh filename=\"package://mammal_description/meshes/shank.stl\"/></geometry></collision></link>\n";
    u += "<link name=\"" + leg + "_FOOT\"><collision><geometry><sphere radius=\"0.025\"/></geometry></collision></link>\n";
    u += "<joint name=\"" + leg + "_HAA\" type=\"revolute\"><parent link=\"base\"/><child link=\"" + leg +
         "_HIP\"/><origin xyz=\"" + xyz(x, y, 0) + "\"/><axis xyz=\"1 0 0\"/><limit lower=\"-0.7\" upper=\"0.7\" effort=\"25\" "
         "velocity=\"10\"/></joint>\n";
    u += "<joint name=\"" + leg + "_HFE\" type=\"revolute\"><parent link=\"" + leg + "_HIP\"/><child link=\"" + leg +
         "_THIGH\"/><origin xyz=\"" + xyz(0, leg[0] == 'L' ? 0.06 : -0.06, 0) + "\"/><axis xyz=\"0 1 0\"/>" + limit + "</joint>\n";
    u += "<joint name=\"" + leg + "_KFE\" type=\"revolute\"><parent link=\"" + leg + "_THIGH\"/><child link=\"" + leg +
         "_SHANK\"/><origin xyz=\"0 0 -0.2\"/><axis xyz=\"0 1 0\"/>" + limit + "</joint>\n";
    u += "<joint name=\"" + leg + "_shank_fixed_" + leg + "_FOOT\" type=\"fixed\"><parent link=\"" + leg +
         "_SHANK\"/><child link=\"" + leg + "_FOOT\"/><origin xyz=\"0 0 -0.2\"/></joint>\n";
  }
  u += "</robot>\n";
  const std::string path = (package / "urdf/mammal.urdf").string();
  std::ofstream(path) << u;
  return path;
}

/// dir/ring_hexapod.urdf: six legs at 30 + 60 k degrees round a round body; returns its path.
inline std::string write_ring_hexapod(const std::string& dir) {
  std::string u = "<?xml version=\"1.0\"?>\n<robot name=\"ring_hexapod\">\n";
  u += "<link name=\"base_link\">" + inertial(1.2, 4e-3) +
       "<collision><geometry><cylinder radius=\"0.11\" length=\"0.05\"/></geometry></collision></link>\n";
  for (int k = 1; k <= 6; ++k) {
    const double a = (30 + 60 * (k - 1)) * M_PI / 180;
    const std::string n = std::to_string(k);
    u += "<link name=\"coxa_" + n + "\">" + inertial(0.05, 1e-5) +
         "<collision><origin xyz=\"0.025 0 0\"/><geometry><box size=\"0.05 0.03 0.03\"/></geometry></collision></link>\n";
    u += "<link name=\"femur_" + n + "\">" + inertial(0.08, 4e-5) +
         "<collision><origin xyz=\"0.04 0 0\"/><geometry><box size=\"0.08 0.02 0.02\"/></geometry></collision></link>\n";
    u += "<link name=\"tibia_" + n + "\">" + inertial(0.06, 6e-5) +
         "<collision><origin xyz=\"0.06 0 0\" rpy=\"0 1.5708 0\"/><geometry><cylinder radius=\"0.008\" length=\"0.12\"/></geometry></collision>"
         "<collision name=\"tip\"><origin xyz=\"0.12 0 0\"/><geometry><sphere radius=\"0.012\"/></geometry></collision></link>\n";
    const std::string limit = "effort=\"2.8\" velocity=\"5.6\"/>";
    u += "<joint name=\"coxa_joint_" + n + "\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"coxa_" + n +
         "\"/><origin xyz=\"" + xyz(0.11 * std::cos(a), 0.11 * std::sin(a), 0) + "\" rpy=\"0 0 " + std::to_string(a) +
         "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1.2\" upper=\"1.2\" " + limit + "</joint>\n";
    u += "<joint name=\"femur_joint_" + n + "\" type=\"revolute\"><parent link=\"coxa_" + n + "\"/><child link=\"femur_" + n +
         "\"/><origin xyz=\"0.05 0 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1.8\" upper=\"1.8\" " + limit + "</joint>\n";
    u += "<joint name=\"tibia_joint_" + n + "\" type=\"revolute\"><parent link=\"femur_" + n + "\"/><child link=\"tibia_" + n +
         "\"/><origin xyz=\"0.08 0 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-2.3\" upper=\"2.3\" " + limit + "</joint>\n";
  }
  u += "</robot>\n";
  const std::string path = dir + "/ring_hexapod.urdf";
  std::ofstream(path) << u;
  return path;
}

}  // namespace locomod::sim::test
