#include <catch2/catch.hpp>
#include <cmath>

#include "sim/metrics.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

Observation at(double t, double x, double y, double z, double yaw) {
  Observation o;
  o.frame.time_s = t;
  o.frame.position[0] = x;
  o.frame.position[1] = y;
  o.frame.position[2] = z;
  o.frame.yaw = yaw;
  return o;
}

}  // namespace

TEST_CASE("RunningStat gives mean, population std and abs mean", "[metrics]") {
  RunningStat s;
  CHECK(s.mean() == 0);
  CHECK(s.std() == 0);
  for (double x : {-1.0, 1.0, 3.0}) s.add(x);
  CHECK(s.mean() == Approx(1.0));
  CHECK(s.std() == Approx(std::sqrt(8.0 / 3.0)));
  CHECK(s.abs_mean() == Approx(5.0 / 3.0));
}

TEST_CASE("distance is along the start heading, lateral positive to the left", "[metrics]") {
  // Facing +y: moving +y is forward, moving -x is to the left.
  const Observation start = at(0, 1, 1, 0.1, M_PI / 2);
  MetricsAccumulator acc(start, 0.0, 1.3, SceneGoal{});
  acc.add(start);
  const RolloutMetrics m = acc.finish(at(6, 0.8, 1.5, 0.1, M_PI / 2 + 0.1), 360);
  CHECK(m.distance_m == Approx(0.5));
  CHECK(m.lateral_m == Approx(0.2));
  CHECK(m.heading_change_deg == Approx(0.1 * 180 / M_PI));
  CHECK(m.steps == 360);
}

TEST_CASE("distance_before_drop stops at the first drop 0.25 m below the start ground", "[metrics]") {
  // The start ground is at z 0.05. The robot sinks to 0.2 m below it and walks on (not a drop),
  // reaches 1.2 m, drops into a pit and crawls on along its floor to 2.0 m.
  const Observation start = at(0, 0, 0, 0.15, 0);
  MetricsAccumulator acc(start, 0.05, 1.3, SceneGoal{});
  acc.add(start);
  acc.add(at(2, 0.8, 0, -0.15, 0));
  acc.add(at(3, 1.2, 0, -0.18, 0));
  acc.add(at(4, 1.1, 0, -0.5, 0));
  acc.add(at(5, 2.0, 0, -0.5, 0));
  const RolloutMetrics fallen = acc.finish(at(6, 2.0, 0, -0.5, 0), 360);
  CHECK(fallen.distance_m == Approx(2.0));
  CHECK(fallen.distance_before_drop_m == Approx(1.2));

  MetricsAccumulator walked(start, 0.05, 1.3, SceneGoal{});
  walked.add(start);
  walked.add(at(3, 0.9, 0, 0.15, 0));
  const RolloutMetrics back = walked.finish(at(6, 0.7, 0, 0.15, 0), 360);
  CHECK(back.distance_before_drop_m == Approx(0.9));  // the furthest point, not the end
}

TEST_CASE("means start at the settle time, heights are above the start ground", "[metrics]") {
  MetricsAccumulator acc(at(0, 0, 0, 0.14, 0), 0.05, 1.3, SceneGoal{});
  acc.add(at(0.0, 0, 0, 0.5, 0));  // before settling: ignored
  Observation a = at(1.3, 0, 0, 0.13, 0);
  a.slipping = true;
  a.box_width = 0.5;
  Observation b = at(1.4, 0, 0, 0.15, 0);
  b.box_width = 0.4;
  b.leg_obstacle_touch = true;
  acc.add(a);
  acc.add(b);
  const RolloutMetrics m = acc.finish(at(1.5, 0, 0, 0.16, 0), 90);
  CHECK(m.height_mean_m == Approx(0.09));
  CHECK(m.height_std_m == Approx(0.01));
  CHECK(m.height_final_m == Approx(0.11));
  CHECK(m.height_gained_m == Approx(0.03));  // from the first settled sample
  CHECK(m.slip == Approx(0.5));
  CHECK(m.obstacle_touch == Approx(0.5));
  CHECK(m.width_mean_m == Approx(0.45));
  CHECK(m.width_max_m == Approx(0.5));
}

TEST_CASE("the goal counts once reached, fell when the body ends upside down", "[metrics]") {
  SceneGoal goal;
  goal.defined = true;
  goal.min = {1, -1, 0};
  goal.max = {2, 1, 1};
  MetricsAccumulator acc(at(0, 0, 0, 0.1, 0), 0, 1.3, goal);
  acc.add(at(2.0, 1.5, 0, 0.1, 0));  // inside
  Observation end = at(3.0, 2.5, 0, 0.1, 0);
  end.tilt = 2.0;
  const RolloutMetrics m = acc.finish(end, 180);
  CHECK(m.reached_goal == 1);
  CHECK(m.fell == 1);
  MetricsAccumulator never(at(0, 0, 0, 0.1, 0), 0, 1.3, goal);
  CHECK(never.finish(at(3.0, 0.5, 0, 0.1, 0), 180).reached_goal == 0);
}
