#include "sim/metrics.h"

#include <algorithm>
#include <cmath>

namespace locomod::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;
// Deeper than any stance sinks (wedged between walls the body centre goes 0.2 m below the ground)
// and shallower than any pit: below it the robot has fallen.
constexpr double kDropM = 0.25;

bool inside(const SceneGoal& g, const double* p) {
  for (int i = 0; i < 3; ++i)
    if (p[i] < g.min[i] || p[i] > g.max[i]) return false;
  return true;
}

}  // namespace

void RunningStat::add(double x) {
  ++n_;
  const double d = x - mean_;
  mean_ += d / n_;
  m2_ += d * (x - mean_);
  abs_sum_ += std::abs(x);
}

double RunningStat::std() const { return n_ ? std::sqrt(m2_ / n_) : 0.0; }

MetricsAccumulator::MetricsAccumulator(const Observation& start, double ground_z, double settle_s,
                                       const SceneGoal& goal)
    : start_xy_(start.frame.position[0], start.frame.position[1]),
      start_yaw_(start.frame.yaw),
      ahead_(std::cos(start_yaw_), std::sin(start_yaw_)),
      ground_z_(ground_z),
      settle_s_(settle_s),
      goal_(goal) {}

double MetricsAccumulator::forward(const SensorFrame& f) const {
  const Eigen::Vector2d d = Eigen::Vector2d(f.position[0], f.position[1]) - start_xy_;
  return d.dot(ahead_);
}

bool MetricsAccumulator::below_drop(const SensorFrame& f) const {
  return f.position[2] - ground_z_ < -kDropM;
}

void MetricsAccumulator::add(const Observation& o) {
  const SensorFrame& f = o.frame;
  if (goal_.defined && inside(goal_, f.position)) reached_goal_ = true;
  dropped_ = dropped_ || below_drop(f);
  if (!dropped_) distance_before_drop_ = std::max(distance_before_drop_, forward(f));
  if (f.time_s + 1e-9 < settle_s_) return;
  const double height = f.position[2] - ground_z_;
  if (!have_first_height_) {
    have_first_height_ = true;
    first_height_ = height;
  }
  yaw_.add(f.yaw - start_yaw_);
  if (f.has_target) heading_error_.add(f.heading_error);
  height_.add(height);
  tilt_.add(o.tilt);
  tilt_max_ = std::max(tilt_max_, o.tilt);
  roll_.add(f.roll);
  pitch_.add(f.pitch);
  width_.add(o.box_width);
  box_height_.add(o.box_height);
  width_max_ = std::max(width_max_, o.box_width);
  box_height_max_ = std::max(box_height_max_, o.box_height);
  slip_steps_ += o.slipping;
  touch_steps_ += o.leg_obstacle_touch;
  optic_steps_ += f.optic_hit;
}

RolloutMetrics MetricsAccumulator::finish(const Observation& end, int steps) const {
  const SensorFrame& f = end.frame;
  RolloutMetrics m{};
  m.duration_s = f.time_s;
  m.steps = steps;
  const Eigen::Vector2d d = Eigen::Vector2d(f.position[0], f.position[1]) - start_xy_;
  m.distance_m = forward(f);
  m.distance_before_drop_m =
      dropped_ || below_drop(f) ? distance_before_drop_ : std::max(distance_before_drop_, m.distance_m);
  m.lateral_m = ahead_.x() * d.y() - ahead_.y() * d.x();
  m.heading_change_deg = (f.yaw - start_yaw_) * kDeg;
  m.heading_abs_mean_deg = yaw_.abs_mean() * kDeg;
  m.heading_std_deg = yaw_.std() * kDeg;
  m.heading_error_deg = f.has_target ? std::abs(f.heading_error) * kDeg : 0.0;
  m.heading_error_abs_mean_deg = heading_error_.abs_mean() * kDeg;
  m.height_mean_m = height_.mean();
  m.height_std_m = height_.std();
  m.height_final_m = f.position[2] - ground_z_;
  m.height_gained_m = have_first_height_ ? m.height_final_m - first_height_ : 0.0;
  m.tilt_abs_mean_deg = tilt_.abs_mean() * kDeg;
  m.tilt_std_deg = tilt_.std() * kDeg;
  m.tilt_max_deg = tilt_max_ * kDeg;
  m.roll_abs_mean_deg = roll_.abs_mean() * kDeg;
  m.roll_std_deg = roll_.std() * kDeg;
  m.pitch_abs_mean_deg = pitch_.abs_mean() * kDeg;
  m.pitch_std_deg = pitch_.std() * kDeg;
  const double n = static_cast<double>(std::max(1L, height_.count()));
  m.slip = slip_steps_ / n;
  m.width_mean_m = width_.mean();
  m.width_max_m = width_max_;
  m.height_box_mean_m = box_height_.mean();
  m.height_max_m = box_height_max_;
  m.obstacle_touch = touch_steps_ / n;
  m.optic_hit_fraction = optic_steps_ / n;
  for (int i = 0; i < 3; ++i) m.final_position[i] = f.position[i];
  m.reached_goal = reached_goal_ || (goal_.defined && inside(goal_, f.position));
  m.fell = end.tilt > M_PI / 2;
  return m;
}

}  // namespace locomod::sim
