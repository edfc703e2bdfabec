// A robot as the simulator uses it: URDF + robot JSON, resolved into indices. Parsed once,
// immutable, shared by every rollout and thread (MuJoCo's mjModel; the world is the mjData).
#pragma once

#include <array>
#include <string>

#include "core/types.h"
#include "sim/robot_config.h"
#include "sim/urdf_model.h"

namespace locomod::sim {

/// The immutable description of a robot. Joint j (controller order BC0, CF0, FT0, ..., FT5)
/// moves urdf.links[joint_link[j]]; in the btMultiBody that link has index joint_link[j] - 1.
struct RobotModel {
  RobotConfig config;
  UrdfModel urdf;
  std::array<int, kJoints> joint_link{};
  std::array<double, kJoints> joint_sign{};
  std::array<std::array<double, 2>, kJoints> joint_clamp{};  // sim convention, rad
  std::array<int, kLegs> foot_link{};                        // link index of each leg's foot
  std::array<int, kLegs> foot_shape{};                       // index of the foot shape in that link's shapes
  int imu_link = 0;
  int optic_link = 0;
  double total_mass = 0;

  /// Controller-convention targets -> clamped sim-convention joint positions.
  std::array<double, kJoints> to_sim(const JointTargets& targets) const;
};

/// Reads robots/<name>.json and the URDF it names; checks that every joint, link and shape
/// the JSON names exists. Throws std::runtime_error naming the file and the field.
RobotModel load_robot_model(const std::string& json_path);

/// The robot called `name` from <LOCOMOD_HOME>/robots/<name>.json, loaded on first use and
/// cached for the life of the process (thread-safe).
const RobotModel& robot_model(const std::string& name);

}  // namespace locomod::sim
