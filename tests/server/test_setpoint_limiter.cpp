#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "server/deploy/setpoint_limiter.h"

using locomod::deploy::SetpointLimiter;

TEST_CASE("the set-point limiter clamps every target and moves it at most its step", "[setpoint_limiter]") {
  SetpointLimiter l({{-1.0, 1.0}, {0.0, 2.0}}, 0.1);
  CHECK_FALSE(l.started());
  CHECK(l.limit({5.0, -3.0}) == std::vector<double>{1.0, 0.0});  // the first targets start it, clamped
  const std::vector<double> second = l.limit({-5.0, 0.05});
  CHECK(second[0] == Approx(0.9));
  CHECK(second[1] == Approx(0.05));
  CHECK(l.limit({std::numeric_limits<double>::quiet_NaN(), 2.0})[0] == Approx(0.9));  // NaN keeps the last
  CHECK(l.reached({0.9, 0.15}));
  CHECK_FALSE(l.reached({0.9, 2.0}));
}

TEST_CASE("the set-point limiter starts from measured joints", "[setpoint_limiter]") {
  SetpointLimiter l({{-1.0, 1.0}}, 0.25);
  l.start({0.5});
  CHECK(l.limit({-1.0})[0] == Approx(0.25));
  CHECK_THROWS_WITH(l.start({0.0, 1.0}), Catch::Contains("2 joints given, the robot has 1"));
  CHECK_THROWS(SetpointLimiter({{0, 1}}, 0.0));
}
