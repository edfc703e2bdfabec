// Whether a robot file maps its URDF the way the controller needs, beyond what loading checks:
// each leg's joints and foot on one chain, tags that agree with where the hips are, mirrored
// legs that the same weight moves alike, a stance inside the clamps with the body clear of the
// ground and every foot on it. `locomod robot check` runs it (docs/robots.md, section 8).
#pragma once

#include <string>
#include <vector>

#include "sim/robot_model.h"

namespace locomod::sim {

/// One problem of a robot's mapping. An error makes a file unusable (the controller would drive
/// the wrong joints); a warning is very likely a mistake but the robot can run.
struct MappingFinding {
  bool error = false;
  std::string field;  // the robot file's field ("legs[2].side")
  std::string what;

  /// "<file>: field '<field>': <what>", as load errors are written.
  std::string line(const RobotModel& robot) const;
};

/// Below this fraction of the leg length between the body's lowest point and the ground in the
/// neutral stance, the body is too low (a step or a stumble puts it on the ground). The shipped
/// robots stand at 0.076 (MORF), 0.083 (hexa) and 0.096 (quad) of theirs.
inline constexpr double kMinBellyClearanceOfLeg = 0.05;

/// A foot more than this fraction of the leg length above the lowest foot does not reach the ground.
inline constexpr double kFootOffGroundOfLeg = 0.1;

/// Every finding on `robot`, errors and warnings, in the order of the file's fields.
std::vector<MappingFinding> check_mapping(const RobotModel& robot);

}  // namespace locomod::sim
