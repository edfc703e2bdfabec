#include "sim/urdf_model.h"

#include "core/text_number.h"
#include "sim/stl_mesh.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace locomod::sim {
namespace {

/// Collects what urdfdom reports through console_bridge while it parses, so that its
/// complaint (which names the element and the bad text) ends up in our exception.
class ErrorCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

// console_bridge's output handler is process-wide.
std::mutex g_parse_mutex;

constexpr size_t kMaxLinks = 1024;

// Robots with thousands of links exist only as meshes, which live in files of their own.
constexpr uintmax_t kMaxUrdfBytes = uintmax_t(16) << 20;

// Attributes that hold numbers. urdfdom reads some of them leniently ("two" as a mass of 0),
// so every one is checked before it parses.
const std::set<std::string> kNumeric = {"value", "xyz", "rpy", "size", "radius", "length", "ixx",    "ixy",
                                        "ixz",   "iyy", "iyz", "izz",  "lower",  "upper",  "effort", "velocity"};

bool all_numbers(const std::string& text) {
  std::istringstream in(text);
  std::string token;
  bool any = false;
  while (in >> token) {
    if (!text_number(token)) return false;
    any = true;
  }
  return any;
}

void check_numbers(const std::string& path, const TiXmlElement* e, const std::string& owner) {
  for (; e; e = e->NextSiblingElement()) {
    std::string where = owner;
    const std::string tag = e->ValueStr();
    if ((tag == "link" || tag == "joint") && e->Attribute("name"))
      where = tag + " '" + *e->Attribute(std::string("name")) + "'";
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
      if (kNumeric.count(a->NameTStr()) && !all_numbers(a->ValueStr()))
        throw std::runtime_error(path + ": " + where + " <" + tag + "> " + a->NameTStr() + ": '" + a->ValueStr() +
                                 "' is not a finite number");
    check_numbers(path, e->FirstChildElement(), where);
  }
}

urdf::ModelInterfaceSharedPtr parse(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": cannot open file");
  if (std::filesystem::file_size(path) > kMaxUrdfBytes)
    throw std::runtime_error(path + ": larger than " + std::to_string(kMaxUrdfBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  // Counted before the XML is built (an upper bound: a "<link" in a comment counts too).
  size_t links = 0;
  for (size_t at = text.find("<link"); at != std::string::npos; at = text.find("<link", at + 5)) ++links;
  if (links > kMaxLinks)
    throw std::runtime_error(path + ": " + std::to_string(links) + " links: more than " + std::to_string(kMaxLinks));
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) throw std::runtime_error(path + ": not valid XML: " + doc.ErrorDesc());
  check_numbers(path, doc.RootElement(), "robot");
  std::lock_guard<std::mutex> lock(g_parse_mutex);
  ErrorCapture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    capture.messages += (capture.messages.empty() ? "" : "; ") + std::string(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) throw std::runtime_error(path + ": not a valid URDF: " + capture.messages);
  return model;
}

Eigen::Isometry3d pose(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized());
  return t;
}

// Magnitudes no legged robot reaches: a mass of a city block, a link 100 m away.
constexpr double kMaxOffset = 100;      // m
constexpr double kMaxMass = 1e4;        // kg, one link
constexpr double kMaxInertia = 1e4;     // kg m^2, one principal moment

struct Context {
  std::string path;
  std::filesystem::path folder;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(path + ": " + where + ": " + what);
  }
  void finite(const std::string& where, double v) const {
    if (!std::isfinite(v)) fail(where, "not a finite number");
  }
  /// Finite and at most `max` in size: a value far outside any legged robot would make the
  /// physics diverge long after the file was accepted.
  void bounded(const std::string& where, double v, double max, const char* unit) const {
    finite(where, v);
    if (std::abs(v) <= max) return;
    char what[96];
    std::snprintf(what, sizeof what, "%g is beyond +-%g %s", v, max, unit);
    fail(where, what);
  }
  void placed(const std::string& where, const Eigen::Isometry3d& pose) const {
    if (!pose.matrix().allFinite()) fail(where, "not a finite pose");
    for (int i = 0; i < 3; ++i) bounded(where, pose.translation()[i], kMaxOffset, "m from its parent frame");
  }
};

// A mesh file named by a URDF: absolute, relative to the URDF, or package://PKG/PATH, where PKG is
// the URDF's folder or one of its ancestors (or a folder of that name beside one of them), as
// ROS lays packages out. Empty when not found; `tried` lists the places looked in.
std::filesystem::path mesh_file(const Context& c, const std::string& uri, std::vector<std::string>& tried) {
  namespace fs = std::filesystem;
  std::string file = uri;
  if (file.rfind("file://", 0) == 0) file = file.substr(7);
  if (file.rfind("package://", 0) != 0) {
    const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : c.folder / file;
    tried.push_back(p.string());
    return fs::is_regular_file(p) ? p : fs::path();
  }
  file = file.substr(10);
  const size_t slash = file.find('/');
  const std::string package = file.substr(0, slash), rest = slash == std::string::npos ? "" : file.substr(slash + 1);
  for (fs::path d = fs::absolute(c.folder); !d.empty(); d = d.parent_path()) {
    for (const fs::path& root : {d, d / package})
      if (root.filename() == package) {
        tried.push_back((root / rest).string());
        if (fs::is_regular_file(root / rest)) return root / rest;
      }
    if (d == d.parent_path()) break;
  }
  return fs::path();
}

UrdfShape shape(const Context& c, const std::string& where, const urdf::Collision& col) {
  if (!col.geometry) c.fail(where, "no geometry");
  UrdfShape s;
  s.name = col.name;
  s.origin = pose(col.origin);
  switch (col.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*col.geometry);
      s.type = UrdfShape::Type::Box;
      s.size = {b.dim.x, b.dim.y, b.dim.z};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*col.geometry);
      s.type = UrdfShape::Type::Cylinder;
      s.size = {cyl.radius, cyl.length, 0};
      break;
    }
    case urdf::Geometry::SPHERE:
      s.type = UrdfShape::Type::Sphere;
      s.size = {static_cast<const urdf::Sphere&>(*col.geometry).radius, 0, 0};
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*col.geometry);
      std::vector<std::string> tried;
      const std::filesystem::path file = mesh_file(c, mesh.filename, tried);
      if (file.empty()) {
        std::string places;
        for (const std::string& t : tried) places += (places.empty() ? "" : ", ") + t;
        c.fail(where, "mesh '" + mesh.filename + "' not found (looked in: " + places + ")");
      }
      std::string ext = file.extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
      if (ext != ".stl") c.fail(where, "mesh '" + mesh.filename + "': only STL meshes are supported (as convex hulls)");
      try {
        for (const Eigen::Vector3d& v : read_stl_vertices(file.string()))
          s.points.push_back(v.cwiseProduct(Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z)));
      } catch (const std::runtime_error& e) {
        c.fail(where, e.what());
      }
      s.type = UrdfShape::Type::Hull;
      Eigen::Vector3d lo = s.points[0], hi = s.points[0];
      for (const Eigen::Vector3d& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      s.size = hi - lo;
      break;
    }
    default:
      c.fail(where, "unsupported collision geometry; use box, cylinder, sphere or an STL mesh");
  }
  for (int i = 0; i < 3; ++i) c.bounded(where + " geometry", s.size[i], kMaxOffset, "m");
  if (s.size[0] <= 0) c.fail(where + " geometry", "size must be positive");
  c.placed(where + " origin", s.origin);
  return s;
}

// A frame link (base_footprint, a sensor frame) may have no inertial when nothing moves it: it
// gets this much, negligible next to any real link, so that the multibody stays well posed.
constexpr double kFrameMass = 1e-4;        // kg
constexpr double kFrameInertia = 1e-9;     // kg m^2

void inertial(const Context& c, const urdf::Link& link, UrdfLink& out) {
  const std::string where = "link '" + link.name + "' inertial";
  if (!link.inertial) {
    const bool frame = !link.parent_joint || link.parent_joint->type == urdf::Joint::FIXED;
    if (!frame) c.fail(where, "missing (a link moved by a joint needs a mass)");
    out.mass = kFrameMass;
    out.inertia = Eigen::Vector3d::Constant(kFrameInertia);
    return;
  }
  const urdf::Inertial& in = *link.inertial;
  c.bounded(where + " mass", in.mass, kMaxMass, "kg");
  for (double v : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz}) c.bounded(where + " inertia", v, kMaxInertia, "kg m^2");
  if (in.mass <= 0) c.fail(where + " mass", "must be positive");
  Eigen::Matrix3d tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  // Bullet wants principal moments; the COM frame takes the eigenvectors as its axes.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
  if (eig.eigenvalues().minCoeff() <= 0) c.fail(where + " inertia", "not positive definite");
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  const Eigen::Isometry3d origin = pose(in.origin);
  c.placed(where + " origin", origin);
  out.mass = in.mass;
  out.inertia = eig.eigenvalues();
  out.com = origin;
  out.com.rotate(axes);
}

void add_link(const Context& c, const urdf::Link& link, int parent, UrdfModel& m) {
  // urdfdom links a child to every joint that names it, so a joint back up the tree (or to a
  // link of another branch) would make this walk go round forever.
  if (m.link_index(link.name) >= 0)
    c.fail("link '" + link.name + "'", "reached twice from the root: joint '" +
                                           (link.parent_joint ? link.parent_joint->name : std::string("?")) +
                                           "' closes a loop (a URDF must be a tree)");
  UrdfLink out;
  out.name = link.name;
  out.parent = parent;
  inertial(c, link, out);
  // Visuals are not read: the physics and the viewer draw the collision shapes.
  for (size_t i = 0; i < link.collision_array.size(); ++i) {
    const urdf::Collision& col = *link.collision_array[i];
    const std::string label = col.name.empty() ? std::to_string(i) : "'" + col.name + "'";
    out.shapes.push_back(shape(c, "link '" + link.name + "' collision " + label, col));
  }
  if (const auto& j = link.parent_joint) {
    const std::string where = "joint '" + j->name + "'";
    out.joint = j->name;
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
      out.revolute = true;
    else if (j->type != urdf::Joint::FIXED)
      c.fail(where + " type", "only revolute, continuous and fixed joints are supported");
    out.parent_to_joint = pose(j->parent_to_joint_origin_transform);
    c.placed(where + " origin", out.parent_to_joint);
    // urdfdom gives a fixed joint no axis; it needs none.
    if (out.revolute) {
      out.axis = {j->axis.x, j->axis.y, j->axis.z};
      if (!out.axis.allFinite() || out.axis.norm() < 1e-9) c.fail(where + " axis", "not a unit vector");
      out.axis.normalize();
      if (j->type == urdf::Joint::REVOLUTE && j->limits) {
        c.finite(where + " limit", j->limits->lower);
        c.finite(where + " limit", j->limits->upper);
        out.limit = {j->limits->lower, j->limits->upper};
      }
      if (j->limits) {
        c.finite(where + " limit", j->limits->effort);
        c.finite(where + " limit", j->limits->velocity);
        out.effort = std::max(0.0, j->limits->effort);
        out.velocity = std::max(0.0, j->limits->velocity);
      }
    }
  }
  const int index = static_cast<int>(m.links.size());
  m.links.push_back(std::move(out));
  for (const auto& child : link.child_links) add_link(c, *child, index, m);
}

}  // namespace

int UrdfModel::link_index(const std::string& name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

int UrdfModel::joint_link_index(const std::string& joint) const {
  for (size_t i = 1; i < links.size(); ++i)
    if (links[i].joint == joint) return static_cast<int>(i);
  return -1;
}

UrdfModel read_urdf(const std::string& path) {
  const urdf::ModelInterfaceSharedPtr model = parse(path);
  const Context c{path, std::filesystem::path(path).parent_path()};
  for (const auto& [name, joint] : model->joints_)
    if (joint->parent_link_name == joint->child_link_name)
      c.fail("joint '" + name + "'", "link '" + joint->child_link_name + "' is its own parent");
  UrdfModel m;
  m.path = path;
  // Depth-first from the root gives every parent a lower index than its children.
  add_link(c, *model->getRoot(), -1, m);
  for (const auto& [name, link] : model->links_)
    if (m.link_index(name) < 0)
      c.fail("link '" + name + "'", "not connected to the root '" + m.links[0].name + "' (a joint closes a loop above it)");
  return m;
}

Eigen::Vector3d farthest_point(const UrdfShape& shape, const Eigen::Isometry3d& shape_in_world,
                               const Eigen::Vector3d& direction) {
  const Eigen::Matrix3d& R = shape_in_world.linear();
  const Eigen::Vector3d centre = shape_in_world.translation();
  // A face square to the direction has a zero component: any point of it is as far, and
  // sign(0) = 0 picks its centre.
  const auto sign = [](double v) { return double((v > 0) - (v < 0)); };
  switch (shape.type) {
    case UrdfShape::Type::Sphere:
      return centre + shape.size[0] * direction;
    case UrdfShape::Type::Box: {
      Eigen::Vector3d p = centre;
      for (int i = 0; i < 3; ++i) p += sign(R.col(i).dot(direction)) * 0.5 * shape.size[i] * R.col(i);
      return p;
    }
    case UrdfShape::Type::Hull: {
      Eigen::Vector3d best = shape_in_world * shape.points[0];
      for (const Eigen::Vector3d& p : shape.points)
        if ((shape_in_world * p).dot(direction) > best.dot(direction)) best = shape_in_world * p;
      return best;
    }
    case UrdfShape::Type::Cylinder: {
      const Eigen::Vector3d axis = R.col(2);
      const Eigen::Vector3d cap = centre + sign(axis.dot(direction)) * 0.5 * shape.size[1] * axis;
      const Eigen::Vector3d across = direction - direction.dot(axis) * axis;  // toward the rim's farthest point
      if (across.norm() < 1e-12) return cap;
      return cap + shape.size[0] * across.normalized();
    }
  }
  return centre;
}

Eigen::Vector3d lowest_point(const UrdfShape& shape, const Eigen::Isometry3d& shape_in_world) {
  return farthest_point(shape, shape_in_world, -Eigen::Vector3d::UnitZ());
}

}  // namespace locomod::sim
