#include "sim/recorder.h"

#include <Eigen/Geometry>

#include "sim/world.h"

namespace locomod::sim {
namespace {

nlohmann::json pose_json(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  return {{"xyz", {t.translation().x(), t.translation().y(), t.translation().z()}},
          {"quat", {q.w(), q.x(), q.y(), q.z()}}};
}

nlohmann::json links_json(const UrdfModel& urdf) {
  static const char* const kTypes[] = {"box", "cylinder", "sphere"};
  nlohmann::json links = nlohmann::json::array();
  for (const UrdfLink& l : urdf.links) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const UrdfShape& s : l.shapes) {
      nlohmann::json j = pose_json(s.origin);
      j["type"] = kTypes[static_cast<int>(s.type)];
      j["size"] = {s.size[0], s.size[1], s.size[2]};
      shapes.push_back(j);
    }
    links.push_back({{"name", l.name}, {"shapes", shapes}});
  }
  return links;
}

}  // namespace

void Recorder::record(const SensorFrame& sensed, const World& world) {
  const UrdfModel& urdf = world.robot().urdf;
  if (links_.empty()) links_ = links_json(urdf);
  std::vector<double> frame;
  for (size_t i = 0; i < urdf.links.size(); ++i) {
    const Eigen::Isometry3d t = world.link_pose(static_cast<int>(i));
    const Eigen::Quaterniond q(t.rotation());
    frame.insert(frame.end(),
                 {t.translation().x(), t.translation().y(), t.translation().z(), q.w(), q.x(), q.y(), q.z()});
  }
  frames_.push_back(sensed);
  poses_.push_back(std::move(frame));
}

nlohmann::json Recorder::to_json() const {
  nlohmann::json frames = nlohmann::json::array();
  for (size_t i = 0; i < frames_.size(); ++i) {
    nlohmann::json poses = nlohmann::json::array();
    for (size_t k = 0; k + 7 <= poses_[i].size(); k += 7)
      poses.push_back(std::vector<double>(poses_[i].begin() + k, poses_[i].begin() + k + 7));
    const SensorFrame& f = frames_[i];
    const nlohmann::json sensors = {
        {"roll", f.roll},
        {"pitch", f.pitch},
        {"yaw", f.yaw},
        {"heading_error", f.heading_error},
        {"has_target", f.has_target != 0},
        {"optic_hit", f.optic_hit != 0},
        {"optic_distance", f.optic_distance},
        {"foot_contact", std::vector<int>(f.foot_contact, f.foot_contact + kLegs)},
        {"foot_slip_speed", std::vector<double>(f.foot_slip_speed, f.foot_slip_speed + kLegs)}};
    frames.push_back({{"t", f.time_s}, {"poses", poses}, {"sensors", sensors}});
  }
  return {{"format", "locomod.recording"}, {"version", 1}, {"links", links_}, {"frames", frames}};
}

}  // namespace locomod::sim
