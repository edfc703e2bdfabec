#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("high: defaults and activation signal", "[high]") { check_advanced_module("high", 6.0, ""); }

TEST_CASE("high reward matches a hand computation: tall and wide is rewarded", "[high]") {
  const RewardBreakdown r = shipped_reward("high", sample_metrics());
  const double stability = 10 * (10 * 0.002 + 3 * rad(2.0) + 4 * rad(1.5) + 4 * rad(3.0));
  CHECK(term(r, "distance") == Approx(1.2));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "height") == Approx(15 * 0.13));
  CHECK(term(r, "width") == Approx(2 * (0.45 - 0.37)));
  CHECK(term(r, "slip") == Approx(-0.6));
  CHECK(r.total == Approx(1.2 - stability + 15 * 0.13 + 2 * (0.45 - 0.37) - 0.6));
}
