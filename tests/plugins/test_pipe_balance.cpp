#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("pipe_balance is a primitive module learned on the pipe that nothing inhibits", "[pipe_balance]") {
  const Behaviour& b = shipped("pipe_balance");
  CHECK(std::string(b.kind) == "primitive");
  CHECK(b.scene == "pipe.json");
  CHECK(b.sensors == std::vector<std::string>{"imu"});
  CHECK(b.inhibits.empty());
}

TEST_CASE("pipe_balance filters the tilt exactly as posture does, step by step", "[pipe_balance]") {
  SignalFilter balance = shipped_filter("pipe_balance");
  SignalFilter posture = shipped_filter("posture");
  SensorFrame frame = frame_at(1.0);
  for (int i = 0; i < 50; ++i) {
    frame.roll = 0.2 * ((i / 10) % 2 ? 1 : -1);  // the body sways from one flank to the other
    CHECK(balance.step(frame) == posture.step(frame));
  }
}

TEST_CASE("pipe_balance: the right flank (positive roll) drives only the right legs", "[pipe_balance]") {
  SignalFilter filter = shipped_filter("pipe_balance");
  SensorFrame frame = frame_at(1.0);
  frame.roll = 0.17;  // about 5 cm off the axis of a 0.7 m pipe
  const double s = 0.04 * 5.0 * 0.17;
  CHECK(near(filter.step(frame), LegSignals{0, 0, 0, s, s, s}));
}

TEST_CASE("pipe_balance reward matches a hand computation: tilt weighs, not inside the instability", "[pipe_balance]") {
  const RewardBreakdown r = shipped_reward("pipe_balance", sample_metrics());
  const double stability = 10 * 0.002 + 3 * rad(2.0) + 4 * rad(3.0);
  CHECK(term(r, "distance") == Approx(2.0));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "tilt_mean") == Approx(-20 * rad(1.5)));
  CHECK(term(r, "slip") == Approx(-0.45));
  CHECK(r.total == Approx(2.0 - stability - 20 * rad(1.5) - 0.45));
}
