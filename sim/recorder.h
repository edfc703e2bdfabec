// Records body and link poses of every control step of a rollout, for replay in a browser.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/types.h"

namespace locomod::sim {

class World;

/// Collects link poses and what the sensors read; to_json() gives {"format":
/// "locomod.recording", "version": 1, "links": [{name, shapes: [{type, size, xyz, quat}]}],
/// "frames": [{t, poses: [[x, y, z, qw, qx, qy, qz] per link], sensors: {roll, pitch, yaw,
/// heading_error, has_target, optic_hit, optic_distance, foot_contact, foot_slip_speed}}]}. Shapes are in the
/// link frame, poses are link frames.
class Recorder {
 public:
  void record(const SensorFrame& frame, const World& world);
  nlohmann::json to_json() const;

 private:
  nlohmann::json links_ = nlohmann::json::array();
  std::vector<SensorFrame> frames_;
  std::vector<std::vector<double>> poses_;  // per frame, 7 numbers per link
};

}  // namespace locomod::sim
