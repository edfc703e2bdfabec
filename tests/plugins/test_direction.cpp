#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

namespace {

SensorFrame towards(double heading_error, double time_s = 2.0) {
  SensorFrame frame = frame_at(time_s);
  frame.has_target = 1;
  frame.heading_error = heading_error;
  return frame;
}

}  // namespace

TEST_CASE("direction has the paper's defaults", "[direction]") {
  const Behaviour& p = shipped("direction");
  CHECK(std::string(p.kind) == "primitive");
  CHECK(p.rollout_seconds == 10.0);
  CHECK(p.noise_sigma == 0.02);
  CHECK(param_defaults(p)["start_time_s"] == 1.5);
  CHECK(p.sensors == std::vector<std::string>{"imu"});  // what locomod run watches for it
}

TEST_CASE("direction: the sides get opposite signs that flip with the heading error", "[direction]") {
  const double f = 0.625 * 1.2 * 0.2;  // 0.375*0 + 0.625*(1.2*0.2)
  SignalFilter right_of_target = shipped_filter("direction");
  CHECK(near(right_of_target.step(towards(0.2)), LegSignals{-f, -f, -f, f, f, f}));
  SignalFilter left_of_target = shipped_filter("direction");
  CHECK(near(left_of_target.step(towards(-0.2)), LegSignals{f, f, f, -f, -f, -f}));
}

TEST_CASE("direction clips each leg's signal to 0.5", "[direction]") {
  SignalFilter filter = shipped_filter("direction");
  CHECK(filter.step(towards(2.0)) == LegSignals{-0.5, -0.5, -0.5, 0.5, 0.5, 0.5});
}

TEST_CASE("direction is silent and frozen before start_time_s", "[direction]") {
  SignalFilter filter = shipped_filter("direction");
  for (double t = 0.0; t < 1.45; t += 1.0 / 60) CHECK(filter.step(towards(0.2, t)) == LegSignals(6, 0.0));
  // The first step after the start sees an untouched filter.
  CHECK(filter.step(towards(0.2, 1.5))[3] == Approx(0.625 * 1.2 * 0.2));

  SignalFilter from_zero = shipped_filter("direction", {{"start_time_s", 0.0}});
  CHECK(from_zero.step(towards(0.2, 0.0))[3] == Approx(0.625 * 1.2 * 0.2));
}

TEST_CASE("direction without a target decays to no signal", "[direction]") {
  SignalFilter filter = shipped_filter("direction");
  const double f = filter.step(towards(0.2))[3];
  SensorFrame no_target = towards(0.3);
  no_target.has_target = 0;
  CHECK(filter.step(no_target)[3] == Approx(0.375 * f));
}

TEST_CASE("direction reward matches a hand computation", "[direction]") {
  const RewardBreakdown r = shipped_reward("direction", sample_metrics());
  const double stability = 30 * 0.002 + 10 * rad(1.5) + 10 * rad(3.0);
  const double height_error = 1.0 - 0.05 / 0.07;
  CHECK(term(r, "distance") == Approx(0.04));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "heading") == Approx(-6 * rad(5.0)));
  CHECK(term(r, "height_error") == Approx(-3 * height_error));
  CHECK(term(r, "slip") == Approx(-0.6));
  CHECK(r.total == Approx(0.04 - stability - 6 * rad(5.0) - 3 * height_error - 0.6));
}

TEST_CASE("direction steers by side tags, on a quadruped too", "[direction]") {
  const double f = 0.625 * 1.2 * 0.2;
  SignalFilter filter = shipped_filter("direction", nullptr, view_of(quadruped()));
  CHECK(near(filter.step(towards(0.2)), LegSignals{-f, f, -f, f}));
}
