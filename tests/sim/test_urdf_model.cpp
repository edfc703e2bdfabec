#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/home.h"
#include "sim/urdf_model.h"
#include "sim_test_support.h"

using namespace locomod::sim;

namespace {

std::string morf_urdf() { return locomod::locomod_home() + "/robots/morf.urdf"; }

/// The MORF URDF with one edit, written to the test build folder.
std::string edited(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = test::text_of(morf_urdf());
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  const std::string path = std::string(LOCOMOD_TEST_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("the MORF URDF reads as 19 links, parents first, 4.2 kg", "[urdf]") {
  const UrdfModel m = read_urdf(morf_urdf());
  REQUIRE(m.links.size() == 19);
  CHECK(m.links[0].name == "body");
  double mass = 0;
  for (size_t i = 0; i < m.links.size(); ++i) {
    mass += m.links[i].mass;
    CHECK(m.links[i].parent < static_cast<int>(i));
  }
  CHECK(mass == Approx(4.2).epsilon(0.01));
  const int tibia = m.joint_link_index("FT3");
  REQUIRE(tibia > 0);
  CHECK(m.links[tibia].name == "tibia3");
  CHECK(m.links[tibia].shapes.size() == 2);
  CHECK(m.joint_link_index("nope") == -1);
  // Limits as written: <limit lower="-3.1416" upper="0.1745" effort="4.1" velocity="4.8"/>.
  CHECK(m.links[tibia].limit[0] == Approx(-3.1416));
  CHECK(m.links[tibia].limit[1] == Approx(0.1745));
  CHECK(m.links[tibia].effort == Approx(4.1));
  CHECK(m.links[tibia].velocity == Approx(4.8));
  CHECK(std::isinf(m.links[0].limit[0]));
}

TEST_CASE("an STL collision mesh becomes a convex hull, found through package:// as ROS lays it out", "[urdf]") {
  namespace fs = std::filesystem;
  const fs::path pkg = fs::path(LOCOMOD_TEST_BINARY_DIR) / "hull_pkg";
  fs::create_directories(pkg / "urdf");
  fs::create_directories(pkg / "meshes");
  // A tetrahedron 2 cm high, its tip down at z = -0.02 (metres after a scale of 0.01).
  std::ofstream(pkg / "meshes" / "toe.stl") << "solid toe\n facet normal 0 0 0\n outer loop\n vertex -1 -1 0\n"
                                              " vertex 1 -1 0\n vertex 0 1 0\n endloop\n endfacet\n"
                                              " facet normal 0 0 0\n outer loop\n vertex -1 -1 0\n vertex 1 -1 0\n"
                                              " vertex 0 0 -2\n endloop\n endfacet\nendsolid toe\n";
  std::string text = test::text_of(morf_urdf());
  const std::string sphere = "<sphere radius=\"0.012\"/>";
  text.replace(text.find(sphere), sphere.size(), "<mesh filename=\"package://hull_pkg/meshes/toe.stl\" scale=\"0.01 0.01 0.01\"/>");
  const std::string path = (pkg / "urdf" / "robot.urdf").string();
  std::ofstream(path) << text;
  const UrdfModel m = read_urdf(path);
  const UrdfShape& toe = m.links[m.link_index("tibia0")].shapes[1];
  REQUIRE(toe.type == UrdfShape::Type::Hull);
  CHECK(toe.points.size() == 4);
  CHECK(toe.size.z() == Approx(0.02));
  CHECK(lowest_point(toe, Eigen::Isometry3d::Identity()).z() == Approx(-0.02));
  text.replace(text.find("toe.stl"), 7, "toe.obj");
  std::ofstream(path) << text;
  CHECK_THROWS_WITH(read_urdf(path), Catch::Contains("toe.obj") && Catch::Contains("not found"));
}

TEST_CASE("a frame link without an inertial is fine on a fixed joint, not on a moving one", "[urdf]") {
  const std::string fixed = edited("frame_link.urdf", "</robot>",
                                   "<link name=\"camera\"/><joint name=\"camera_j\" type=\"fixed\"><parent link=\"body\"/>"
                                   "<child link=\"camera\"/><origin xyz=\"0.2 0 0.05\"/></joint></robot>");
  const UrdfModel m = read_urdf(fixed);
  REQUIRE(m.links.size() == 20);
  CHECK(m.links[m.link_index("camera")].mass < 1e-3);
  CHECK_FALSE(m.links[m.link_index("camera")].revolute);
  const std::string moving = edited("moving_frame.urdf", "</robot>",
                                    "<link name=\"camera\"/><joint name=\"camera_j\" type=\"revolute\"><parent link=\"body\"/>"
                                    "<child link=\"camera\"/><axis xyz=\"0 0 1\"/>"
                                    "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>");
  CHECK_THROWS_WITH(read_urdf(moving), Catch::Contains("link 'camera' inertial") && Catch::Contains("needs a mass"));
}

TEST_CASE("a broken URDF fails with an error naming the file and the element", "[urdf]") {
  SECTION("missing file") {
    CHECK_THROWS_WITH(read_urdf("/nonexistent/morf.urdf"), Catch::Contains("/nonexistent/morf.urdf"));
  }
  SECTION("missing mesh") {
    const std::string path = edited("bad_mesh.urdf", "<sphere radius=\"0.012\"/>", "<mesh filename=\"foot.stl\"/>");
    CHECK_THROWS_WITH(read_urdf(path), Catch::Contains(path) && Catch::Contains("link 'tibia0'") &&
                                           Catch::Contains("mesh 'foot.stl' not found"));
  }
  SECTION("missing package mesh: the error lists where it looked") {
    const std::string path =
        edited("bad_package.urdf", "<sphere radius=\"0.012\"/>", "<mesh filename=\"package://legs/meshes/foot.stl\"/>");
    const std::string folder = std::filesystem::absolute(std::filesystem::path(path).parent_path()).string();
    CHECK_THROWS_WITH(read_urdf(path), Catch::Contains("mesh 'package://legs/meshes/foot.stl' not found (looked in: " +
                                                       folder + "/legs/meshes/foot.stl, "));
  }
  SECTION("bad number") {
    const std::string path = edited("bad_number.urdf", "<mass value=\"2.4\"/>", "<mass value=\"two\"/>");
    CHECK_THROWS_WITH(read_urdf(path), Catch::Contains(path) && Catch::Contains("two"));
  }
  SECTION("non-positive mass") {
    const std::string path = edited("zero_mass.urdf", "<mass value=\"2.4\"/>", "<mass value=\"0\"/>");
    CHECK_THROWS_WITH(read_urdf(path), Catch::Contains("link 'body' inertial mass"));
  }
}

TEST_CASE("the lowest point of a sphere, a box and a cylinder in any pose", "[urdf]") {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = Vector3d(1, 2, 3);
  UrdfShape sphere;
  sphere.type = UrdfShape::Type::Sphere;
  sphere.size = {0.5, 0, 0};
  CHECK(lowest_point(sphere, at).isApprox(Vector3d(1, 2, 2.5)));

  UrdfShape box;
  box.size = {0.4, 0.2, 0.1};
  CHECK(lowest_point(box, at).z() == Approx(2.95));
  CHECK(lowest_point(box, at).head<2>().isApprox(Eigen::Vector2d(1, 2)));  // a level face: its centre
  Eigen::Isometry3d tilted = at;
  tilted.rotate(AngleAxisd(M_PI / 4, Vector3d::UnitY()));  // the 0.4 x 0.1 face stands on an edge
  const double expected = 3 - (0.2 + 0.05) * std::sqrt(0.5);
  CHECK(lowest_point(box, tilted).z() == Approx(expected));

  UrdfShape cylinder;
  cylinder.type = UrdfShape::Type::Cylinder;
  cylinder.size = {0.1, 0.6, 0};  // radius, length; axis z
  CHECK(lowest_point(cylinder, at).z() == Approx(2.7));
  Eigen::Isometry3d lying = at;
  lying.rotate(AngleAxisd(M_PI / 2, Vector3d::UnitX()));  // axis horizontal: rests on its side
  CHECK(lowest_point(cylinder, lying).z() == Approx(2.9));
  Eigen::Isometry3d leaning = at;
  leaning.rotate(AngleAxisd(M_PI / 6, Vector3d::UnitX()));
  CHECK(lowest_point(cylinder, leaning).z() == Approx(3 - 0.3 * std::cos(M_PI / 6) - 0.1 * std::sin(M_PI / 6)));
}

TEST_CASE("a URDF that is not a tree is refused, not walked forever", "[urdf]") {
  SECTION("a fixed joint from a tibia back to the body's leg closes a loop below the root") {
    const std::string path = edited("loop.urdf", "</robot>",
                                    "<joint name=\"loop_j\" type=\"fixed\"><parent link=\"tibia0\"/>"
                                    "<child link=\"coxa0\"/></joint></robot>");
    CHECK_THROWS_WITH(read_urdf(path), Catch::Contains(path) && Catch::Contains("closes a loop"));
  }
  SECTION("a joint whose parent is its own child") {
    const std::string path = edited("self_parent.urdf", "</robot>",
                                    "<link name=\"ring\"><inertial><mass value=\"0.1\"/>"
                                    "<inertia ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" iyy=\"1e-5\" iyz=\"0\" izz=\"1e-5\"/></inertial></link>"
                                    "<joint name=\"ring_j\" type=\"fixed\"><parent link=\"ring\"/><child link=\"ring\"/></joint></robot>");
    CHECK_THROWS_WITH(read_urdf(path), Catch::Contains(path) && Catch::Contains("joint 'ring_j'") &&
                                           Catch::Contains("its own parent"));
  }
}

TEST_CASE("a URDF with magnitudes no robot has is refused, naming the element", "[urdf]") {
  struct Huge {
    const char* tag;
    const char* from;
    const char* to;
    const char* says;
  };
  const std::vector<Huge> cases = {
      {"huge_mass", "<mass value=\"2.4\"/>", "<mass value=\"1e300\"/>", "link 'body' inertial mass"},
      {"huge_inertia", "ixx=\"4e-06\"", "ixx=\"1e300\"", "link 'tibia0' inertial inertia"},
      {"huge_origin", "<origin xyz=\"0.14 0.02 -0.01\"", "<origin xyz=\"1e300 0.02 -0.01\"", "joint 'BC0' origin"},
      {"huge_shape", "<sphere radius=\"0.012\"/>", "<sphere radius=\"1e300\"/>", "link 'tibia0' collision 'foot' geometry"},
  };
  for (const Huge& h : cases) {
    INFO(h.tag);
    const std::string path = edited(std::string(h.tag) + ".urdf", h.from, h.to);
    CHECK_THROWS_WITH(read_urdf(path), Catch::Contains(path) && Catch::Contains(h.says) && Catch::Contains("beyond"));
  }
}

TEST_CASE("a URDF of more than 1,024 links is refused before its XML is built", "[urdf]") {
  std::string links;
  for (int i = 0; i < 1100; ++i)
    links += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
             "\" type=\"fixed\"><parent link=\"body\"/><child link=\"l" + std::to_string(i) + "\"/></joint>";
  const std::string path = edited("many_links.urdf", "</robot>", links + "</robot>");
  CHECK_THROWS_WITH(read_urdf(path), Catch::Contains(path) && Catch::Contains("links: more than 1024"));
}
