#include "sim/urdf_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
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

// Attributes that hold numbers. urdfdom reads some of them leniently ("two" as a mass of 0),
// so every one is checked before it parses.
const std::set<std::string> kNumeric = {"value", "xyz", "rpy", "size", "radius", "length", "ixx",    "ixy",
                                        "ixz",   "iyy", "iyz", "izz",  "lower",  "upper",  "effort", "velocity"};

bool all_numbers(const std::string& text) {
  std::istringstream in(text);
  std::string token;
  bool any = false;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) return false;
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
  TiXmlDocument doc;
  if (!doc.LoadFile(path)) throw std::runtime_error(path + ": not valid XML: " + doc.ErrorDesc());
  check_numbers(path, doc.RootElement(), "robot");
  std::lock_guard<std::mutex> lock(g_parse_mutex);
  ErrorCapture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDFFile(path);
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

struct Context {
  std::string path;
  std::filesystem::path folder;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(path + ": " + where + ": " + what);
  }
  void finite(const std::string& where, double v) const {
    if (!std::isfinite(v)) fail(where, "not a finite number");
  }
};

void check_mesh(const Context& c, const std::string& where, const urdf::Geometry& g) {
  if (g.type != urdf::Geometry::MESH) return;
  std::string file = static_cast<const urdf::Mesh&>(g).filename;
  for (const std::string prefix : {"file://", "package://"})
    if (file.rfind(prefix, 0) == 0) file = file.substr(prefix.size());
  const std::filesystem::path p =
      std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : c.folder / file;
  if (!std::filesystem::is_regular_file(p)) c.fail(where, "mesh '" + file + "' not found");
}

UrdfShape shape(const Context& c, const std::string& where, const urdf::Collision& col) {
  if (!col.geometry) c.fail(where, "no geometry");
  check_mesh(c, where, *col.geometry);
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
    default:
      c.fail(where, "mesh collision shapes are not supported; use box, cylinder or sphere");
  }
  for (int i = 0; i < 3; ++i) c.finite(where + " geometry", s.size[i]);
  if (s.size[0] <= 0) c.fail(where + " geometry", "size must be positive");
  if (!s.origin.matrix().allFinite()) c.fail(where + " origin", "not a finite pose");
  return s;
}

void inertial(const Context& c, const urdf::Link& link, UrdfLink& out) {
  const std::string where = "link '" + link.name + "' inertial";
  if (!link.inertial) c.fail(where, "missing (every link needs a mass)");
  const urdf::Inertial& in = *link.inertial;
  for (double v : {in.mass, in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz}) c.finite(where, v);
  if (in.mass <= 0) c.fail(where + " mass", "must be positive");
  Eigen::Matrix3d tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  // Bullet wants principal moments; the COM frame takes the eigenvectors as its axes.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
  if (eig.eigenvalues().minCoeff() <= 0) c.fail(where + " inertia", "not positive definite");
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  const Eigen::Isometry3d origin = pose(in.origin);
  out.mass = in.mass;
  out.inertia = eig.eigenvalues();
  out.com = origin;
  out.com.rotate(axes);
}

void add_link(const Context& c, const urdf::Link& link, int parent, UrdfModel& m) {
  UrdfLink out;
  out.name = link.name;
  out.parent = parent;
  inertial(c, link, out);
  for (size_t i = 0; i < link.visual_array.size(); ++i)
    if (link.visual_array[i]->geometry)
      check_mesh(c, "link '" + link.name + "' visual " + std::to_string(i), *link.visual_array[i]->geometry);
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
    if (!out.parent_to_joint.matrix().allFinite()) c.fail(where + " origin", "not a finite pose");
    // urdfdom gives a fixed joint no axis; it needs none.
    if (out.revolute) {
      out.axis = {j->axis.x, j->axis.y, j->axis.z};
      if (!out.axis.allFinite() || out.axis.norm() < 1e-9) c.fail(where + " axis", "not a unit vector");
      out.axis.normalize();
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
  UrdfModel m;
  m.path = path;
  // Depth-first from the root gives every parent a lower index than its children.
  add_link(c, *model->getRoot(), -1, m);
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
