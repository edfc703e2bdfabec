#include "sim/robot_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "core/controller.h"
#include "core/home.h"
#include "sim/stance.h"

namespace locomod::sim {
namespace {

// Without declared sizes, MORF's ratios: a learned gait carries the body higher than the neutral
// stance does, and MORF's desired walking height, 0.07 m, is 1.2 times its 0.059 m stance
// height; its optic cut-off, 0.115 m, is 0.95 of the ray's range to the ground with the body
// at that walking height (0.121 m).
constexpr double kWalkHeightOfStanding = 1.2;
constexpr double kOpticCutoffOfRange = 0.95;

std::string field_error(const RobotModel& m, const std::string& field, const std::string& what) {
  return m.config.path + ": field '" + field + "': " + what;
}

// The joints' URDF positions in the neutral stance, one per link.
std::vector<double> stance_positions(const RobotModel& m) {
  std::vector<double> q(m.urdf.links.size(), 0.0);
  const int groups = m.layout.joints_per_leg();
  const double gain = mean_kernel_sum();
  for (int j = 0; j < m.joint_count(); ++j)
    q[m.joint_link[j]] = std::clamp(m.joint_sign[j] * gain * m.config.stance[j % groups] + m.joint_zero[j],
                                    m.joint_clamp[j][0], m.joint_clamp[j][1]);
  return q;
}

// Hip to foot along the leg's chain, fully stretched: the distances between consecutive joint
// origins plus the last joint to the foot shape's far end.
double leg_length(const RobotModel& m, const std::vector<Eigen::Isometry3d>& poses, int leg) {
  const std::vector<int> chain = m.leg_chain(leg);
  double length = 0;
  for (size_t i = 1; i < chain.size(); ++i)
    length += (poses[chain[i]].translation() - poses[chain[i - 1]].translation()).norm();
  const int foot = m.foot_link[leg];
  const UrdfShape& shape = m.urdf.links[foot].shapes[m.foot_shape[leg]];
  const Eigen::Isometry3d at = poses[foot] * shape.origin;
  const Eigen::Vector3d last = poses[chain.back()].translation();
  const Eigen::Vector3d out = (at.translation() - last).normalized();
  return length + (farthest_point(shape, at, out) - last).norm();
}

void resolve_leg(RobotModel& m, int leg, std::vector<std::string>& problems) {
  const LegConfig& l = m.config.legs[leg];
  const std::string prefix = "legs[" + std::to_string(leg) + "]";
  for (size_t g = 0; g < l.joints.size(); ++g) {
    const JointConfig& jc = l.joints[g];
    const std::string field = prefix + ".joints[" + std::to_string(g) + "].urdf";
    int link = m.urdf.joint_link_index(jc.urdf);
    if (link < 0)
      problems.push_back(field_error(m, field, "joint '" + jc.urdf + "' not in " + m.urdf.path));
    else if (!m.urdf.links[link].revolute)
      problems.push_back(field_error(m, field, "joint '" + jc.urdf + "' is not revolute in " + m.urdf.path));
    else if (std::count(m.joint_link.begin(), m.joint_link.end(), link))
      problems.push_back(field_error(m, field, "joint '" + jc.urdf + "' is already used by another leg or joint"));
    m.joint_link.push_back(link);
    m.joint_sign.push_back(jc.sign);
    m.joint_zero.push_back(jc.zero);
    m.joint_clamp.push_back(jc.clamp);
  }
  const int foot = m.urdf.link_index(l.foot.link);
  m.foot_link.push_back(foot);
  m.foot_shape.push_back(-1);
  if (foot < 0)
    problems.push_back(field_error(m, prefix + ".foot.link", "link '" + l.foot.link + "' not in " + m.urdf.path));
  else if (m.urdf.links[foot].shapes.empty())
    problems.push_back(field_error(m, prefix + ".foot.link", "link '" + l.foot.link + "' has no collision shape"));
}

// The foot shapes: named ones now, the lowest in the stance for the others.
void find_feet(RobotModel& m, const std::vector<Eigen::Isometry3d>& poses, std::vector<std::string>& problems) {
  for (int leg = 0; leg < m.leg_count(); ++leg) {
    const FootConfig& f = m.config.legs[leg].foot;
    const int link = m.foot_link[leg];
    if (f.collision.empty()) {
      m.foot_shape[leg] = lowest_shape(m.urdf, poses, link);
      continue;
    }
    const auto& shapes = m.urdf.links[link].shapes;
    const auto it = std::find_if(shapes.begin(), shapes.end(), [&](const UrdfShape& s) { return s.name == f.collision; });
    if (it == shapes.end())
      problems.push_back(field_error(m, "legs[" + std::to_string(leg) + "].foot.collision",
                                     "link '" + f.link + "' has no collision named '" + f.collision + "' in " +
                                         m.urdf.path));
    else
      m.foot_shape[leg] = static_cast<int>(it - shapes.begin());
  }
}

int link_or_problem(const RobotModel& m, const std::string& link, const std::string& field,
                    std::vector<std::string>& problems) {
  const int i = m.urdf.link_index(link);
  if (i < 0) problems.push_back(field_error(m, field, "link '" + link + "' not in " + m.urdf.path));
  return std::max(i, 0);
}

void measure_stance(RobotModel& m, const std::vector<Eigen::Isometry3d>& poses) {
  const BodyExtent e = body_extent(m.urdf, poses);
  StanceMeasure& s = m.stance;
  // Heights are the IMU's, as the metrics measure them (a root such as base_footprint may sit
  // anywhere); the body is the root and every link fixed to it.
  const Eigen::Vector3d imu = poses[m.imu_link] * Eigen::Vector3d(m.config.imu.xyz.data());
  s.standing_height = imu.z() - e.min.z();
  s.width = e.width();
  s.height = e.height();
  s.head_x = -1e300;
  double tail_x = 1e300;
  std::vector<bool> body(m.urdf.links.size(), false);
  for (size_t i = 0; i < m.urdf.links.size(); ++i) {
    const UrdfLink& link = m.urdf.links[i];
    body[i] = i == 0 || (!link.revolute && body[link.parent]);
    if (!body[i]) continue;
    for (const UrdfShape& shape : link.shapes) {
      const Eigen::Isometry3d at = poses[i] * shape.origin;
      s.head_x = std::max(s.head_x, farthest_point(shape, at, Eigen::Vector3d::UnitX()).x());
      tail_x = std::min(tail_x, farthest_point(shape, at, -Eigen::Vector3d::UnitX()).x());
    }
  }
  if (tail_x > s.head_x) s.head_x = tail_x = imu.x();  // a body without shapes: its IMU
  s.body_length = s.head_x - tail_x;
  for (int leg = 0; leg < m.leg_count(); ++leg) {
    const UrdfShape& foot = m.urdf.links[m.foot_link[leg]].shapes[m.foot_shape[leg]];
    s.feet.push_back(lowest_point(foot, poses[m.foot_link[leg]] * foot.origin));
  }
  const DeclaredSizes& d = m.config.sizes;
  RobotLayout& l = m.layout;
  l.walk_height_m = d.walk_height.value_or(kWalkHeightOfStanding * s.standing_height);
  const Eigen::Vector3d optic = poses[m.optic_link] * Eigen::Vector3d(m.config.optic.mount.xyz.data());
  s.optic_range = (l.walk_height_m + optic.z() - imu.z()) / std::cos(m.config.optic.forward_of_down);

  l.width_m = d.width.value_or(s.width);
  l.height_m = d.height.value_or(s.height);
  l.leg_length_m = 0;
  for (int leg = 0; leg < m.leg_count(); ++leg) {
    l.legs[leg].tags.hip_x_m = poses[m.leg_chain(leg).front()].translation().x();
    l.leg_length_m += leg_length(m, poses, leg) / m.leg_count();
  }
  m.head_x = d.head_x.value_or(s.head_x);
  m.optic_cutoff = m.config.optic.cutoff.value_or(kOpticCutoffOfRange * s.optic_range);
}

}  // namespace

std::map<std::string, double> RobotModel::scene_variables() const {
  return {{"robot_head_x", head_x},
          {"robot_leg_length", layout.leg_length_m},
          {"robot_standing_height", stance.standing_height},
          {"robot_walk_height", layout.walk_height_m},
          {"robot_width", layout.width_m},
          {"robot_height", layout.height_m}};
}

std::vector<int> RobotModel::leg_chain(int leg) const {
  const int groups = layout.joints_per_leg();
  std::vector<int> links(joint_link.begin() + leg * groups, joint_link.begin() + (leg + 1) * groups);
  std::sort(links.begin(), links.end());  // parents come before their children
  return links;
}

void RobotModel::to_sim(const JointTargets& targets, std::vector<double>& q) const {
  q.resize(joint_link.size());
  for (size_t j = 0; j < q.size(); ++j)
    q[j] = std::clamp(joint_sign[j] * targets[j] + joint_zero[j], joint_clamp[j][0], joint_clamp[j][1]);
}

RobotModel load_robot_model(const std::string& json_path) {
  RobotModel m;
  m.config = read_robot_config(json_path);
  try {
    m.urdf = read_urdf(m.config.urdf);
  } catch (const std::runtime_error& e) {
    throw RobotFileError({field_error(m, "urdf", e.what())});
  }
  std::vector<std::string> problems;
  if (m.urdf.links[0].name != m.config.base_link)
    problems.push_back(field_error(m, "base_link", "'" + m.config.base_link + "' is not the root of " + m.urdf.path +
                                                       " (root: '" + m.urdf.links[0].name + "')"));
  m.layout.robot = m.config.name;
  m.layout.joint_groups = m.config.joint_groups;
  m.layout.stance = m.config.stance;
  for (int leg = 0; leg < static_cast<int>(m.config.legs.size()); ++leg) {
    const LegConfig& l = m.config.legs[leg];
    m.layout.legs.push_back({l.name, {l.side, l.position, 0.0, l.phase}});
    resolve_leg(m, leg, problems);
  }
  m.imu_link = link_or_problem(m, m.config.imu.link, "sensors.imu.link", problems);
  m.optic_link = link_or_problem(m, m.config.optic.mount.link, "sensors.optic.link", problems);
  if (!problems.empty()) throw RobotFileError(problems);
  const std::vector<double> q = stance_positions(m);
  for (int j = 0; j < m.joint_count(); ++j) m.stance.joints.push_back(q[m.joint_link[j]]);
  const std::vector<Eigen::Isometry3d> poses = link_poses(m.urdf, q);
  find_feet(m, poses, problems);
  if (!problems.empty()) throw RobotFileError(problems);
  measure_stance(m, poses);
  for (const UrdfLink& link : m.urdf.links) m.total_mass += link.mass;
  return m;
}

std::string robot_file(const std::string& name_or_path) {
  const bool path = name_or_path.find('/') != std::string::npos ||
                    (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".json") == 0);
  return path ? name_or_path : resolve_data_file(name_or_path, "robots");
}

const RobotModel& robot_model(const std::string& name_or_path) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<const RobotModel>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[name_or_path];
  if (!slot) slot = std::make_unique<const RobotModel>(load_robot_model(robot_file(name_or_path)));
  return *slot;
}

}  // namespace locomod::sim
