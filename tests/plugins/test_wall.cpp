#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("wall: defaults and activation signal", "[wall]") {
  check_advanced_module("wall", 12.0, "direction,obstacle");
}

TEST_CASE("wall reward matches a hand computation: climbing is rewarded", "[wall]") {
  const RewardBreakdown r = shipped_reward("wall", sample_metrics());
  const double stability = 4 * rad(1.5) + 4 * rad(3.0);
  CHECK(term(r, "distance") == Approx(0.24));
  CHECK(term(r, "climb") == Approx(6 * 0.12));
  CHECK(term(r, "stability") == Approx(-stability));
  CHECK(term(r, "slip") == Approx(-0.45));
  CHECK(r.total == Approx(0.24 + 6 * 0.12 - stability - 0.45));
}
