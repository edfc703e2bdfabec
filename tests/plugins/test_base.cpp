#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("base has the paper's defaults and no filter", "[base]") {
  const Behaviour& p = shipped("base");
  CHECK(std::string(p.kind) == "base");
  CHECK(p.rollout_seconds == 6.0);
  CHECK(p.noise_sigma == 0.02);
  CHECK(p.inhibits.empty());
  CHECK(p.filter == FilterSource::None);
  CHECK(p.code == nullptr);  // a manifest and no code
  CHECK(param_defaults(p)["desired_height"] == 1.0);  // the robot's walk height
  SignalFilter filter = shipped_filter("base");
  CHECK(filter.step(frame_at(2.0)) == LegSignals(6, 0.0));
}

TEST_CASE("base reward matches a hand computation", "[base]") {
  const RewardBreakdown r = shipped_reward("base", sample_metrics());
  const double stability = 120 * 0.002 + 3 * rad(2.0) + 4 * rad(1.5) + 4 * rad(3.0);
  const double height_error = 1.0 - 0.05 / 0.07;
  CHECK(term(r, "distance") == Approx(1.2));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "height_error") == Approx(-3.0 * height_error));
  CHECK(term(r, "slip") == Approx(-0.45));
  CHECK(r.total == Approx(1.2 - stability - 3.0 * height_error - 0.45));
}

TEST_CASE("base height error is zero at the desired height and follows an override", "[base]") {
  RolloutMetrics m = sample_metrics();
  m.height_mean_m = 0.07;
  CHECK(term(shipped_reward("base", m), "height_error") == 0.0);
  CHECK(term(shipped_reward("base", m, {{"desired_height", 0.1 / 0.07}}), "height_error") ==
        Approx(-3.0 * 0.3));
}

TEST_CASE("base's desired height is the robot's: on a robot twice MORF's size it is twice as high", "[base]") {
  RobotLayout big = hexapod();
  big.walk_height_m = 0.14;
  RolloutMetrics m = sample_metrics();
  m.height_mean_m = 0.07;  // MORF's walk height, half this robot's
  CHECK(term(shipped_reward("base", m, nullptr, view_of(big)), "height_error") == Approx(-3.0 * 0.5));
}
