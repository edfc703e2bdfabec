#include "sim/robot_model.h"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "core/home.h"

namespace locomod::sim {
namespace {

int link_or_fail(const RobotModel& m, const std::string& link, const std::string& field) {
  const int i = m.urdf.link_index(link);
  if (i < 0)
    throw std::runtime_error(m.config.path + ": field '" + field + "': link '" + link + "' not in " + m.urdf.path);
  return i;
}

}  // namespace

std::array<double, kJoints> RobotModel::to_sim(const JointTargets& targets) const {
  std::array<double, kJoints> q{};
  for (int j = 0; j < kJoints; ++j) q[j] = std::clamp(joint_sign[j] * targets[j], joint_clamp[j][0], joint_clamp[j][1]);
  return q;
}

RobotModel load_robot_model(const std::string& json_path) {
  RobotModel m;
  m.config = read_robot_config(json_path);
  m.urdf = read_urdf(m.config.urdf);
  if (m.urdf.links[0].name != m.config.base_link)
    throw std::runtime_error(json_path + ": field 'base_link': '" + m.config.base_link + "' is not the root of " +
                             m.urdf.path + " (root: '" + m.urdf.links[0].name + "')");
  for (int leg = 0; leg < kLegs; ++leg) {
    const LegConfig& l = m.config.legs[leg];
    const std::string prefix = "legs[" + std::to_string(leg) + "]";
    for (int g = 0; g < kJointGroups; ++g) {
      const int j = leg * kJointGroups + g;
      const int link = m.urdf.joint_link_index(l.joints[g]);
      if (link < 0)
        throw std::runtime_error(m.urdf.path + ": joint '" + l.joints[g] + "' (named in " + json_path + " field '" +
                                 prefix + ".joints[" + std::to_string(g) + "]') not found");
      if (!m.urdf.links[link].revolute)
        throw std::runtime_error(m.urdf.path + ": joint '" + l.joints[g] + "': must be revolute");
      m.joint_link[j] = link;
      m.joint_sign[j] = l.signs[g];
      m.joint_clamp[j] = l.clamps[g];
    }
    m.foot_link[leg] = link_or_fail(m, l.foot_link, prefix + ".foot_link");
    const auto& shapes = m.urdf.links[m.foot_link[leg]].shapes;
    const auto it = std::find_if(shapes.begin(), shapes.end(),
                                 [&](const UrdfShape& s) { return s.name == m.config.foot_collision; });
    if (it == shapes.end())
      throw std::runtime_error(m.urdf.path + ": link '" + l.foot_link + "': no collision named '" +
                               m.config.foot_collision + "' (field 'foot_collision' of " + json_path + ")");
    m.foot_shape[leg] = static_cast<int>(it - shapes.begin());
  }
  m.imu_link = link_or_fail(m, m.config.imu.link, "sensors.imu.link");
  m.optic_link = link_or_fail(m, m.config.optic.mount.link, "sensors.optic.link");
  for (const UrdfLink& link : m.urdf.links) m.total_mass += link.mass;
  return m;
}

const RobotModel& robot_model(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<const RobotModel>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[name];
  if (!slot) slot = std::make_unique<const RobotModel>(load_robot_model(locomod_home() + "/robots/" + name + ".json"));
  return *slot;
}

}  // namespace locomod::sim
