// What robots/<name>.json says about a robot beyond its URDF: legs with their tags, gait phases
// and joints (sign, zero, clamp), the foot, the neutral stance, servo limits, sensor mounts and
// the physics settings it was tuned with. Format "locomod.robot" version 2 (docs/robots.md).
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_api.h"

namespace locomod::sim {

/// The robot of a command, job or evaluation plan that names none: the paper's.
inline constexpr const char* kDefaultRobot = "morf";

/// One joint of a leg. The URDF angle is sign x controller angle + zero, then clamped.
struct JointConfig {
  std::string urdf;  // the URDF joint's name
  double sign = 1;
  double zero = 0;                // rad
  std::array<double, 2> clamp{};  // URDF convention, rad
};

/// The link that carries a leg's foot, and which of its collision shapes is the foot: the one
/// named `collision`, or when that is empty the link's lowest shape in the neutral stance.
struct FootConfig {
  std::string link;
  std::string collision;
};

/// One leg in controller order: its name, tags (+1 left / -1 right; front, middle or hind),
/// gait phase and joints (one per joint group).
struct LegConfig {
  std::string name;
  int side = 1;
  LocomodLegPosition position = LOCOMOD_LEG_FRONT;
  double phase = 0;
  std::vector<JointConfig> joints;
  FootConfig foot;
};

/// Position servo limits and gains (MORF: Dynamixel XM430 in position mode).
struct ServoConfig {
  double max_torque = 4.0;  // N m
  double max_speed = 1.8;   // rad/s
  double kp = 60;           // N m/rad
  double kd = 0.3;          // N m s/rad
  double armature = 0.004;  // kg m^2: gearbox-reflected rotor inertia added about each joint axis
  // s: time constant of the first-order low-pass on the velocity the damping uses (0: none). The
  // filter keeps the explicit damping stable at physics steps where the raw velocity chatters.
  double velocity_filter = 0;
};

/// A sensor fixed to a link: position in the link frame.
struct SensorMount {
  std::string link;
  std::array<double, 3> xyz{};
};

/// The head's optic distance sensor: a ray tilted forward from straight down. Without a
/// declared cut-off the robot model derives one from the stance.
struct OpticConfig {
  SensorMount mount;
  double forward_of_down = 0;  // rad
  std::optional<double> cutoff;  // m
};

/// Sizes a robot file may declare instead of having them measured from the stance (MORF
/// declares the values its rewards and scenes were tuned with).
struct DeclaredSizes {
  std::optional<double> walk_height, width, height, head_x;  // m
};

/// Physics settings of the world (the settings found stable for a position-controlled hexapod).
struct PhysicsConfig {
  double rate_hz = 240;
  double controller_rate_hz = 60;
  int solver_iterations = 10;
  double friction = 1.0;
  double link_damping = 0.04;
  double erp2 = 0.08;
  double linear_slop = 1e-5;
  double least_squares_residual = 1e-7;
};

/// The parsed robots/<name>.json.
struct RobotConfig {
  std::string name;
  std::string description;
  std::string path;  // the JSON file, for error messages
  std::string urdf;  // resolved path of the URDF
  std::string base_link;
  std::vector<std::string> joint_groups;
  std::string gait;  // the gait's name ("tripod", "trot", ...): a label, the phases are the data
  std::vector<LegConfig> legs;
  /// The neutral stance as the base's weight per kernel for each joint group: a joint stands at
  /// about mean_kernel_sum() (6.24) times it, in controller convention (rad).
  std::vector<double> stance;
  DeclaredSizes sizes;
  ServoConfig servo;
  SensorMount imu;
  OpticConfig optic;
  PhysicsConfig physics;
  /// The deploy section as written (null when absent): the deploy room reads it
  /// (server/deploy/deploy_config.h), as nothing here needs it.
  nlohmann::json deploy;
};

/// Every problem found in a robot file or its URDF, one line each ("<file>: field '...': ...").
class RobotFileError : public std::runtime_error {
 public:
  explicit RobotFileError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Reads a robot JSON file; the URDF path is resolved against its folder. Throws
/// RobotFileError listing every problem, each naming the file and the field; unknown keys are
/// refused.
RobotConfig read_robot_config(const std::string& path);

/// The robot file's word for a leg position: "front", "middle" or "hind".
const char* position_name(int position);

}  // namespace locomod::sim
