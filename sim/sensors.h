// What the robot senses each control step (IMU, optic distance ray, foot contacts and slip)
// plus what the metrics need beyond that (tilt, link bounding box, leg-obstacle touches).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/attitude.h"
#include "core/types.h"
#include "sim/scene.h"

namespace locomod::sim {

class World;

/// One control step's readings: the controller's SensorFrame and the extras only metrics use.
struct Observation {
  SensorFrame frame{};
  double tilt = 0;        // rad, angle between body z and world z
  double box_width = 0;   // m, lateral extent of all links in the body frame
  double box_height = 0;  // m, vertical extent of all links in the body frame
  bool leg_obstacle_touch = false;
  bool slipping = false;  // some foot in contact moves faster than the slip threshold
};

/// Reads a World's robot. Stateful: unwraps yaw and differentiates foot positions for slip,
/// so use one per rollout and call read() once per control step.
class Sensors {
 public:
  /// Horizontal foot speed above which a foot in contact slips (the original's threshold).
  static constexpr double kSlipSpeed = 0.025;

  explicit Sensors(World& world);
  /// target: the active waypoint, or nullptr.
  Observation read(double time_s, const SceneWaypoint* target);

 private:
  void read_contacts(Observation& o) const;
  void read_optic(Observation& o) const;
  void read_box(const Eigen::Isometry3d& body, Observation& o) const;
  Eigen::Vector3d foot_position(int leg) const;

  World& world_;
  bool first_ = true;
  YawUnwrapper unwrap_;
  double last_time_ = 0;
  std::vector<Eigen::Vector3d> last_foot_;
};

/// The world-frame heading from (x, y) to a waypoint, rad: what an operator steering the robot
/// to it asks for (along the way to it when the waypoint has a lookahead).
double heading_to(const SceneWaypoint& target, double x, double y);

}  // namespace locomod::sim
