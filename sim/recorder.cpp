#include "sim/recorder.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/robot_model.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace locomod::sim {
namespace {

double rounded(double x) { return std::round(x * 1e5) / 1e5; }

template <typename Range>
nlohmann::json numbers(const Range& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(rounded(v));
  return out;
}

/// Position and orientation as 7 numbers x, y, z, qw, qx, qy, qz.
std::array<double, 7> pose7(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  return {t.translation().x(), t.translation().y(), t.translation().z(), q.w(), q.x(), q.y(), q.z()};
}

nlohmann::json shape_json(const std::string& name, const char* type, const Eigen::Vector3d& size,
                          const Eigen::Isometry3d& pose) {
  const std::array<double, 7> p = pose7(pose);
  nlohmann::json j = {{"type", type},
                      {"size", numbers(std::array<double, 3>{size.x(), size.y(), size.z()})},
                      {"xyz", numbers(std::array<double, 3>{p[0], p[1], p[2]})},
                      {"quat", numbers(std::array<double, 4>{p[3], p[4], p[5], p[6]})}};
  if (!name.empty()) j["name"] = name;
  return j;
}

Eigen::Isometry3d scene_pose(const Vec3& position, const Vec3& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(position[0], position[1], position[2]);
  // Bullet's setEulerZYX(yaw, pitch, roll), as the scene builder places the bodies.
  t.rotate(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
  return t;
}

nlohmann::json scene_json(const Scene& scene) {
  nlohmann::json bodies = nlohmann::json::array();
  for (const SceneBox& b : scene.boxes)
    bodies.push_back(shape_json(b.name, "box", {b.size[0], b.size[1], b.size[2]}, scene_pose(b.position, b.rpy)));
  // Scene cylinders lie along their x; turned so that, like URDF cylinders, their axis is z.
  for (const SceneCylinder& c : scene.cylinders)
    bodies.push_back(shape_json(c.name, "cylinder", {c.radius, c.length, 0},
                                scene_pose(c.position, c.rpy) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY())));
  return {{"name", scene.name}, {"ground", scene.ground}, {"bodies", bodies}};
}

nlohmann::json links_json(const UrdfModel& urdf) {
  // A hull is drawn as its bounding box: the viewer draws primitives.
  static const char* const kTypes[] = {"box", "cylinder", "sphere", "box"};
  nlohmann::json links = nlohmann::json::array();
  for (const UrdfLink& l : urdf.links) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const UrdfShape& s : l.shapes) {
      Eigen::Isometry3d origin = s.origin;
      if (s.type == UrdfShape::Type::Hull) {
        Eigen::Vector3d lo = s.points[0], hi = s.points[0];
        for (const Eigen::Vector3d& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        origin.translate((lo + hi) / 2);
      }
      shapes.push_back(shape_json("", kTypes[static_cast<int>(s.type)], s.size, origin));
    }
    links.push_back({{"name", l.name}, {"shapes", shapes}});
  }
  return links;
}

nlohmann::json sensors_json(const SensorFrame& f) {
  return {{"roll", rounded(f.roll)},
          {"pitch", rounded(f.pitch)},
          {"yaw", rounded(f.yaw)},
          {"heading_error", rounded(f.heading_error)},
          {"has_target", f.has_target != 0},
          {"optic_hit", f.optic_hit != 0},
          {"optic_distance", rounded(f.optic_distance)},
          {"foot_contact", std::vector<int>(f.foot_contact, f.foot_contact + f.leg_count)},
          {"foot_slip_speed", numbers(std::vector<double>(f.foot_slip_speed, f.foot_slip_speed + f.leg_count))}};
}

}  // namespace

void Recorder::begin(const RobotModel& robot, const Scene& scene) {
  nlohmann::json joints = nlohmann::json::array();
  for (const LegConfig& leg : robot.config.legs)
    for (const JointConfig& joint : leg.joints) joints.push_back(joint.urdf);
  header_ = {{"scene", scene_json(scene)}, {"joints", joints}, {"links", links_json(robot.urdf)}};
  modules_.clear();
  frames_.clear();
}

void Recorder::record(const SensorFrame& sensed, const JointTargets& targets,
                      const std::vector<Controller::Contribution>& contributions, const World& world) {
  const RobotModel& robot = world.robot();
  Frame f{sensed, {}, targets, JointTargets(robot.joint_count()), {}};
  for (size_t i = 0; i < robot.urdf.links.size(); ++i) {
    const std::array<double, 7> p = pose7(world.link_pose(static_cast<int>(i)));
    f.poses.insert(f.poses.end(), p.begin(), p.end());
  }
  for (int j = 0; j < robot.joint_count(); ++j) f.positions[j] = robot.to_controller(j, world.joint_position(j));
  for (const Controller::Contribution& c : contributions) {
    const auto it = std::find(modules_.begin(), modules_.end(), c.name);
    f.contributions.emplace_back(it - modules_.begin(), c.value);
    if (it == modules_.end()) modules_.push_back(c.name);
  }
  frames_.push_back(std::move(f));
}

nlohmann::json Recorder::to_json() const {
  nlohmann::json frames = nlohmann::json::array();
  for (const Frame& f : frames_) {
    nlohmann::json poses = nlohmann::json::array();
    for (size_t k = 0; k + 7 <= f.poses.size(); k += 7)
      poses.push_back(numbers(std::vector<double>(f.poses.begin() + k, f.poses.begin() + k + 7)));
    nlohmann::json contributions(modules_.size(), nullptr);
    for (const auto& [module, value] : f.contributions) contributions[module] = numbers(value);
    frames.push_back({{"t", rounded(f.sensed.time_s)},
                      {"poses", poses},
                      {"targets", numbers(f.targets)},
                      {"positions", numbers(f.positions)},
                      {"contributions", contributions},
                      {"sensors", sensors_json(f.sensed)}});
  }
  nlohmann::json j = header_;
  j["format"] = "locomod.recording";
  j["version"] = 2;
  j["modules"] = modules_;
  j["frames"] = frames;
  return j;
}

}  // namespace locomod::sim
