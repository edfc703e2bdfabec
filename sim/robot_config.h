// What robots/<name>.json says about a robot beyond its URDF: legs, signs, clamps, servo
// limits, sensor mounts and the physics settings it was tuned with.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/types.h"

namespace locomod::sim {

/// One leg: its three joints (BC, CF, FT), the sign from controller to sim convention per
/// joint, the joint clamps in sim convention (radians) and the link that carries the foot.
struct LegConfig {
  std::string name;
  std::array<std::string, kJointGroups> joints;
  std::array<double, kJointGroups> signs{};
  std::array<std::array<double, 2>, kJointGroups> clamps{};
  std::string foot_link;
};

/// Position servo limits and gains (Dynamixel XM430 in position mode).
struct ServoConfig {
  double max_torque = 4.0;  // N m
  double max_speed = 1.8;   // rad/s
  double kp = 60;           // N m/rad
  double kd = 0.3;          // N m s/rad
  double armature = 0.004;  // kg m^2: gearbox-reflected rotor inertia added about each joint axis
};

/// A sensor fixed to a link: position in the link frame.
struct SensorMount {
  std::string link;
  std::array<double, 3> xyz{};
};

/// The head's optic distance sensor: a ray tilted forward from straight down.
struct OpticConfig {
  SensorMount mount;
  double forward_of_down = 0;  // rad
  double cutoff = 0.115;       // m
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

/// The parsed robots/<name>.json. Legs are in controller order (0..5).
struct RobotConfig {
  std::string name;
  std::string path;  // the JSON file, for error messages
  std::string urdf;  // resolved path of the URDF
  std::string base_link;
  std::array<LegConfig, kLegs> legs;
  std::string foot_collision;  // name of the foot's collision element on the foot link
  ServoConfig servo;
  SensorMount imu;
  OpticConfig optic;
  PhysicsConfig physics;
};

/// Reads a robot JSON file; the URDF path is resolved against its folder. Throws
/// std::runtime_error naming the file and the field.
RobotConfig read_robot_config(const std::string& path);

}  // namespace locomod::sim
