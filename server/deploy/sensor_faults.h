// `locomod sim-robot --fault`: sensor faults injected into what the simulated robot publishes
// (a topic falls silent, the IMU sends NaN), and when the first fault began on the wall clock.
#pragma once

#include <string>
#include <vector>

#include "server/deploy/sim_link.h"

namespace locomod::deploy {

/// A sensor fault injected from one simulated time to another: a topic falls silent (Silent:
/// IMU, range and joint states), or the IMU sends NaN.
struct SensorFault {
  enum class Kind { Silent, ImuSilent, RangeSilent, ImuNan };
  Kind kind = Kind::Silent;
  double from_s = 0;
  double to_s = 1e300;
};

/// Parses "silent@3", "imu-nan@3:3.5" (KIND@FROM[:TO], seconds). Throws std::invalid_argument.
SensorFault parse_sensor_fault(const std::string& text);

/// "SECONDS" of a command-line value as a time; throws std::invalid_argument naming `what`.
double seconds_of(const std::string& text, const std::string& what);

/// Publishes readings through the faults in force, and measures when the first fault began: when
/// the first message it silences was due (one period after the last one actually sent, however
/// late that went out), or when the first NaN one went out (CLOCK_MONOTONIC, s).
class FaultInjector {
 public:
  /// `period_wall_s`: one control period in wall seconds.
  FaultInjector(std::vector<SensorFault> faults, double period_wall_s);
  /// The readings of simulated time `t` with the faults of `t` applied.
  void publish(SimLink& link, RobotReadings r, double t);
  /// As publish(), and the first fault's start noted when it falls at `t`.
  void publish_timed(SimLink& link, const RobotReadings& r, double t);
  /// The first fault's start; negative before it.
  double fault_wall_s() const { return fault_wall_s_; }

 private:
  bool faulty(SensorFault::Kind kind, double t) const;

  std::vector<SensorFault> faults_;
  double period_wall_s_;
  double first_fault_s_ = 1e300;
  double fault_wall_s_ = -1, last_publish_wall_s_ = -1;
};

}  // namespace locomod::deploy
