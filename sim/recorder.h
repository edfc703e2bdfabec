// Records what a rollout did at every control step (poses, sensors, joint targets and
// positions, module contributions), for plots and replay in a browser.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/controller.h"
#include "core/types.h"

namespace locomod::sim {

struct RobotModel;
struct Scene;
class World;

/// Collects one rollout; to_json() gives {"format": "locomod.recording", "version": 2,
/// "scene": {name, ground, bodies: [{name, type, size, xyz, quat}]}, "joints": [URDF names],
/// "links": [{name, shapes: [{type, size, xyz, quat}]}], "modules": [base first, then every
/// module seen], "frames": [{t, poses: [[x, y, z, qw, qx, qy, qz] per link], targets: [one per
/// joint], positions: [same], contributions: [[same] per entry of "modules", null while absent],
/// sensors: {...}}]}. Shapes are in the link frame, poses are link frames; a cylinder's size
/// is (radius, length, 0) with its axis along the shape's z (scene cylinders included).
/// Targets are what the controller sent and positions what the joints measured at the same
/// instant, both in controller convention (rad); contributions sum to the targets. Numbers
/// are rounded to 1e-5, far finer than any plot or replay needs.
class Recorder {
 public:
  /// Starts a recording: forgets earlier frames, takes the robot's shapes and the scene's bodies.
  void begin(const RobotModel& robot, const Scene& scene);
  /// One control step: the sensed frame, the targets sent for it and what each module added.
  void record(const SensorFrame& frame, const JointTargets& targets,
              const std::vector<Controller::Contribution>& contributions, const World& world);
  nlohmann::json to_json() const;

 private:
  struct Frame {
    SensorFrame sensed;
    std::vector<double> poses;  // 7 numbers per link
    JointTargets targets, positions;
    std::vector<std::pair<size_t, JointTargets>> contributions;  // index into modules_
  };

  nlohmann::json header_ = nlohmann::json::object();
  std::vector<std::string> modules_;  // every module seen, in order of appearance
  std::vector<Frame> frames_;
};

}  // namespace locomod::sim
