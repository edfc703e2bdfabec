#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("posture has the paper's defaults", "[posture]") {
  const Behaviour& p = shipped("posture");
  CHECK(std::string(p.kind) == "primitive");
  CHECK(p.rollout_seconds == 6.0);
  CHECK(p.noise_sigma == 0.1);
  CHECK(p.sensors == std::vector<std::string>{"imu"});  // what locomod run watches for it
}

TEST_CASE("posture: left side down (negative roll) drives only the left legs 0-2", "[posture]") {
  SignalFilter filter = shipped_filter("posture");
  SensorFrame frame = frame_at(1.0);
  frame.roll = -0.1;
  const double s1 = 0.04 * 5.0 * 0.1;  // 0.96*0 + 0.04*(5*0.1)
  CHECK(near(filter.step(frame), LegSignals{s1, s1, s1, 0, 0, 0}));
  const double s2 = 0.96 * s1 + 0.04 * 0.5;
  CHECK(filter.step(frame)[2] == Approx(s2));
}

TEST_CASE("posture: right side down (positive roll) drives only the right legs 3-5 with its magnitude", "[posture]") {
  SignalFilter filter = shipped_filter("posture");
  SensorFrame frame = frame_at(1.0);
  frame.roll = 0.2;
  const double s = 0.04 * 5.0 * 0.2;
  const LegSignals signal = filter.step(frame);
  CHECK(signal[0] == 0.0);
  CHECK(signal[2] == 0.0);
  CHECK(signal[3] == Approx(s));
  CHECK(signal[5] == Approx(s));
}

TEST_CASE("posture's filter smooths: one tilted step barely moves the signal", "[posture]") {
  SignalFilter filter = shipped_filter("posture");
  SensorFrame frame = frame_at(1.0);
  frame.roll = -0.1;
  for (int i = 0; i < 200; ++i) filter.step(frame);
  frame.roll = 0.1;
  const LegSignals after_flip = filter.step(frame);
  CHECK(after_flip[0] == Approx(0.5 * 0.92).epsilon(0.01));  // 0.96*0.5 + 0.04*(-0.5)
  CHECK(after_flip[3] == 0.0);
}

TEST_CASE("posture reward matches a hand computation", "[posture]") {
  const RewardBreakdown r = shipped_reward("posture", sample_metrics());
  const double stability = 0.002 + 8 * rad(2.0) + rad(3.0);
  CHECK(term(r, "distance") == Approx(0.8));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "tilt_mean") == Approx(-40 * rad(1.5)));
  CHECK(term(r, "tilt_std") == Approx(-10 * rad(0.8)));
  CHECK(term(r, "slip") == Approx(-0.3));
  CHECK(r.total == Approx(0.8 - stability - 40 * rad(1.5) - 10 * rad(0.8) - 0.3));
}

TEST_CASE("posture drives the legs tagged with the low side, whatever their order", "[posture]") {
  const RobotLayout quad = quadruped();  // left, right, left, right
  SignalFilter filter = shipped_filter("posture", nullptr, view_of(quad));
  SensorFrame frame = frame_at(1.0);
  frame.roll = -0.1;  // left side down
  const double s = 0.04 * 5.0 * 0.1;
  CHECK(near(filter.step(frame), LegSignals{s, 0, s, 0}));
}

TEST_CASE("posture's counter_gain drives the high side the other way, and 0 is the paper's filter", "[posture]") {
  SensorFrame frame = frame_at(1.0);
  frame.roll = -0.1;  // left side down
  const double s = 0.04 * 5.0 * 0.1;
  CHECK(param_defaults(shipped("posture"))["counter_gain"] == 0.0);
  SignalFilter both = shipped_filter("posture", {{"counter_gain", 1.0}}, view_of(quadruped()));
  CHECK(near(both.step(frame), LegSignals{s, -s, s, -s}));
  SignalFilter half = shipped_filter("posture", {{"counter_gain", 0.5}});
  CHECK(near(half.step(frame), LegSignals{s, s, s, -s / 2, -s / 2, -s / 2}));
}
