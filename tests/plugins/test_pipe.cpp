#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("pipe: defaults and activation signal", "[pipe]") {
  check_advanced_module("pipe", 14.0, "obstacle,posture");
}

TEST_CASE("pipe reward matches a hand computation: roll weighs most", "[pipe]") {
  const RewardBreakdown r = shipped_reward("pipe", sample_metrics());
  const double stability = 10 * 0.002 + 3 * rad(2.0) + 16 * rad(1.5) + 4 * rad(3.0);
  CHECK(term(r, "distance") == Approx(2.0));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "slip") == Approx(-0.45));
  CHECK(r.total == Approx(2.0 - stability - 0.45));
}
