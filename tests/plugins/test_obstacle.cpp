#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("obstacle has the paper's defaults", "[obstacle]") {
  const Behaviour& p = shipped("obstacle");
  CHECK(std::string(p.kind) == "primitive");
  CHECK(p.rollout_seconds == 14.0);
  CHECK(p.noise_sigma == 0.02);
  CHECK(p.inhibits.empty());
  CHECK(p.sensors == std::vector<std::string>{"range"});  // what locomod run watches for it
}

TEST_CASE("obstacle passes a hit through three low-pass filters to the front legs", "[obstacle]") {
  SignalFilter filter = shipped_filter("obstacle");
  SensorFrame hit = frame_at(1.0);
  hit.optic_hit = 1;
  // y1 = 0.5*0 + 0.5*10 = 5, y2 = 0.5*0 + 0.5*5 = 2.5, y3 = 0.95*0 + 0.05*2.5 = 0.125
  CHECK(near(filter.step(hit), LegSignals{0.125, 0, 0, 0.125, 0, 0}));
  // y1 = 7.5, y2 = 1.25 + 3.75 = 5, y3 = 0.95*0.125 + 0.05*5 = 0.36875
  CHECK(filter.step(hit)[0] == Approx(0.36875));
}

TEST_CASE("obstacle's signal outlasts the hit, then decays", "[obstacle]") {
  SignalFilter filter = shipped_filter("obstacle");
  SensorFrame hit = frame_at(1.0);
  hit.optic_hit = 1;
  for (int i = 0; i < 30; ++i) filter.step(hit);
  const SensorFrame clear = frame_at(1.5);
  double previous = filter.step(clear)[3];
  CHECK(previous > 7.0);
  CHECK(previous < 10.0);
  for (int i = 0; i < 30; ++i) {  // about half a second later it is still well above zero
    const LegSignals s = filter.step(clear);
    CHECK(s[3] < previous);
    CHECK(s[1] == 0.0);
    previous = s[3];
  }
  CHECK(previous > 1.0);
  for (int i = 0; i < 300; ++i) previous = filter.step(clear)[0];
  CHECK(previous < 1e-5);
}

TEST_CASE("obstacle's filter follows overridden constants and the activation", "[obstacle]") {
  SignalFilter filter = shipped_filter("obstacle", {{"hit_value", 2.0}, {"lpf_a3", 0.0}});
  SensorFrame hit = frame_at(1.0);
  hit.optic_hit = 1;
  CHECK(filter.step(hit, 0.5)[0] == Approx(0.5 * 0.5));  // y1 = 1, y2 = 0.5, y3 = y2
}

TEST_CASE("obstacle reward matches a hand computation", "[obstacle]") {
  const RewardBreakdown r = shipped_reward("obstacle", sample_metrics());
  const double stability = 0.002 + rad(2.0) + rad(1.5) + rad(3.0);
  CHECK(term(r, "distance") == Approx(0.2));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "collision") == Approx(-0.25));
  CHECK(term(r, "slip") == Approx(-0.3));
  CHECK(r.total == Approx(0.2 - stability - 0.25 - 0.3));
}

TEST_CASE("obstacle drives whichever legs are tagged front, on any robot", "[obstacle]") {
  // A quadruped's front legs are 0 and 1; with the legs listed in another order, wherever they are.
  const RobotLayout quad = quadruped();
  SensorFrame hit = frame_at(1.0);
  hit.optic_hit = 1;
  SignalFilter on_quad = shipped_filter("obstacle", nullptr, view_of(quad));
  CHECK(near(on_quad.step(hit), LegSignals{0.125, 0.125, 0, 0}));
  RobotLayout front_last = quad;
  std::swap(front_last.legs[0], front_last.legs[3]);
  SignalFilter reordered = shipped_filter("obstacle", nullptr, view_of(front_last));
  CHECK(near(reordered.step(hit), LegSignals{0, 0.125, 0, 0.125}));
}
