// A robot as the simulator uses it: URDF + robot JSON, resolved into indices. Parsed once,
// immutable, shared by every rollout and thread (MuJoCo's mjModel; the world is the mjData).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/robot_layout.h"
#include "core/types.h"
#include "sim/robot_config.h"
#include "sim/urdf_model.h"

namespace locomod::sim {

/// What the neutral stance measures (sim/stance.h), whether or not the robot file declares sizes.
struct StanceMeasure {
  double standing_height = 0;  // the IMU above the lowest point, m
  double width = 0;            // lateral extent, m
  double height = 0;           // vertical extent, m
  double head_x = 0;           // the front of the body's shapes (root and links fixed to it), root frame, m
  double optic_range = 0;      // optic sensor to the ground along its ray, body at the walk height, m
  double body_length = 0;      // extent of the body's shapes along x, m
  std::vector<Eigen::Vector3d> feet;  // each foot shape's lowest point, body frame, m
  std::vector<double> joints;         // each joint's position (controller order, URDF convention, rad)
};

/// The immutable description of a robot. Joint j (controller order: leg by leg, a leg's joints
/// in joint-group order) moves urdf.links[joint_link[j]]; in the btMultiBody that link has
/// index joint_link[j] - 1.
struct RobotModel {
  RobotConfig config;
  UrdfModel urdf;
  /// Legs, tags, phases and the sizes rewards use: declared in the file, else from the stance.
  RobotLayout layout;
  StanceMeasure stance;
  std::vector<int> joint_link;
  std::vector<double> joint_sign;
  std::vector<double> joint_zero;                   // rad
  std::vector<std::array<double, 2>> joint_clamp;   // URDF convention, rad
  std::vector<int> foot_link;                       // link index of each leg's foot
  std::vector<int> foot_shape;                      // index of the foot shape in that link's shapes
  int imu_link = 0;
  int optic_link = 0;
  double optic_cutoff = 0;  // m: declared, else 0.95 of stance.optic_range
  double head_x = 0;        // m: declared, else stance.head_x; where scenes measure from
  double total_mass = 0;

  /// What scenes may use of this robot: robot_head_x, robot_leg_length, robot_standing_height,
  /// robot_walk_height, robot_width and robot_height (m).
  std::map<std::string, double> scene_variables() const;
  int joint_count() const { return static_cast<int>(joint_link.size()); }
  int leg_count() const { return static_cast<int>(foot_link.size()); }
  /// The links of a leg's joints from the body out (the URDF's order, which is the joint
  /// groups' order only when the file lists them so).
  std::vector<int> leg_chain(int leg) const;
  /// Controller-convention targets -> clamped URDF-convention joint positions, into q.
  void to_sim(const JointTargets& targets, std::vector<double>& q) const;
  /// A URDF-convention joint position in controller convention (unclamped).
  double to_controller(int joint, double q) const { return joint_sign[joint] * (q - joint_zero[joint]); }
};

/// Reads a robot JSON file and the URDF it names; checks that every joint, link and shape the
/// JSON names exists. Throws RobotFileError listing every problem, each naming file and field.
RobotModel load_robot_model(const std::string& json_path);

/// A robot by name (<LOCOMOD_HOME>/robots/<name>.json) or by path (anything with a '/' or
/// ending in .json), loaded on first use and cached for the life of the process (thread-safe).
const RobotModel& robot_model(const std::string& name_or_path);

/// The robot file robot_model() reads for `name_or_path`.
std::string robot_file(const std::string& name_or_path);

}  // namespace locomod::sim
