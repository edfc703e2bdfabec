#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("low: defaults and activation signal", "[low]") {
  check_advanced_module("low", 6.0, "posture,obstacle");
}

TEST_CASE("low reward matches a hand computation: a tall body is punished", "[low]") {
  const RewardBreakdown r = shipped_reward("low", sample_metrics());
  const double stability = 10 * (10 * 0.002 + 3 * rad(2.0) + 4 * rad(1.5) + 4 * rad(3.0));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "height") == Approx(-60 * (0.15 - 0.16)));
  CHECK(r.total == Approx(1.2 - stability - 60 * (0.15 - 0.16) - 0.6));
}
