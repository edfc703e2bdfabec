// `locomod robot init URDF`: drafts the robot file (robots/NAME.json, docs/robots.md) of a URDF
// from its geometry alone: the legs and their tags, the joint groups, each joint's sign, zero
// and clamp, the feet, a neutral stance, the gait, servo gains and the sensors. Every choice is
// explained in a note, and what only the real robot can tell is listed for a person to confirm.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace locomod::sim {

/// A drafted robot file with the reasons for it.
struct RobotDraft {
  nlohmann::ordered_json file;        // the robot file, "format": "locomod.robot" version 2
  std::vector<std::string> notes;     // what was inferred and why, one line each
  std::vector<std::string> confirm;   // what a person must check on the real robot
};

/// Drafts the robot file of `urdf_path`, to be saved as `out_path` (its "urdf" is relative to
/// that file's folder). Throws std::runtime_error naming the URDF when it has no legs to find.
RobotDraft draft_robot(const std::string& urdf_path, const std::string& out_path);

/// Drafts, saves the file as `out_path` and measures it once loaded: the clamps narrowed from the
/// URDF's limits by kinematic_clamps() and the optic ray aimed at the ground ahead of the front
/// feet at the walking height both need the stance.
RobotDraft init_robot(const std::string& urdf_path, const std::string& out_path);

}  // namespace locomod::sim
