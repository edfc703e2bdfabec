#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("narrow: defaults and activation signal", "[narrow]") {
  check_advanced_module("narrow", 6.0, "posture,obstacle");
}

TEST_CASE("narrow reward matches a hand computation: a wide stance is punished", "[narrow]") {
  const RewardBreakdown r = shipped_reward("narrow", sample_metrics());
  const double stability = 10 * (10 * 0.002 + 3 * rad(2.0) + 4 * rad(1.5) + 4 * rad(3.0));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "width") == Approx(-60 * (0.48 - 0.37)));
  CHECK(r.total == Approx(1.2 - stability - 60 * (0.48 - 0.37) - 0.6));
}
