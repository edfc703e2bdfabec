// Accumulates a rollout's observations into RolloutMetrics (the original implementation's terms, without the
// original's quirks: see docs/simulation.md, "Metrics").
#pragma once

#include <Eigen/Geometry>

#include "core/types.h"
#include "sim/scene.h"
#include "sim/sensors.h"

namespace locomod::sim {

/// Running mean and population standard deviation (Welford), for one signal.
class RunningStat {
 public:
  void add(double x);
  double mean() const { return n_ ? mean_ : 0.0; }
  double std() const;
  double abs_mean() const { return n_ ? abs_sum_ / n_ : 0.0; }
  long count() const { return n_; }

 private:
  long n_ = 0;
  double mean_ = 0, m2_ = 0, abs_sum_ = 0;
};

/// Collects every control step; means and spreads only over steps at or after settle_s.
/// Heights are relative to ground_z, the ground under the start position.
class MetricsAccumulator {
 public:
  MetricsAccumulator(const Observation& start, double ground_z, double settle_s, const SceneGoal& goal);
  void add(const Observation& o);
  /// Metrics after the last observation `end` (the state when the rollout stopped).
  RolloutMetrics finish(const Observation& end, int steps) const;
  /// Whether some observation so far had the body in the goal region.
  bool reached_goal() const { return reached_goal_; }

 private:
  double forward(const SensorFrame& f) const;  // displacement along the start heading
  bool below_drop(const SensorFrame& f) const;
  Eigen::Vector2d start_xy_;
  double start_yaw_;
  Eigen::Vector2d ahead_;  // unit vector of the start heading
  double ground_z_;
  double settle_s_;
  SceneGoal goal_;
  bool reached_goal_ = false;
  bool have_first_height_ = false;
  double first_height_ = 0;
  RunningStat yaw_, heading_error_, height_, tilt_, roll_, pitch_, width_, box_height_;
  double width_max_ = 0, box_height_max_ = 0, tilt_max_ = 0;
  bool dropped_ = false;
  double distance_before_drop_ = 0;
  long slip_steps_ = 0, touch_steps_ = 0, optic_steps_ = 0;
};

}  // namespace locomod::sim
