// The last safety stage before the joints: every target clamped to the robot file's range and
// moved at most a set-point speed per control step, whatever the controller asked for.
#pragma once

#include <array>
#include <vector>

namespace locomod::deploy {

/// Clamps and a set-point speed limit on URDF-convention joint targets. Always applied: to the
/// controller's targets and to the neutral stance the watchdog commands alike.
class SetpointLimiter {
 public:
  /// max_step: the most a target may move in one control step, rad (speed x period).
  SetpointLimiter(std::vector<std::array<double, 2>> clamps, double max_step);

  /// Starts from q (measured joints, or the first targets when the robot reports none).
  void start(const std::vector<double>& q);
  bool started() const { return !last_.empty(); }
  /// The targets to send for `wanted`: each clamped, then at most max_step from the last sent;
  /// a non-finite entry keeps the last. Before start() the clamped `wanted` starts it.
  const std::vector<double>& limit(const std::vector<double>& wanted);
  /// Whether the last targets sent are `wanted` (clamped): a ramp to it is over.
  bool reached(const std::vector<double>& wanted) const;
  double max_step() const { return max_step_; }

 private:
  std::vector<std::array<double, 2>> clamps_;
  double max_step_;
  std::vector<double> last_;
};

}  // namespace locomod::deploy
