#include <catch2/catch.hpp>

#include "server/deploy/sensor_watchdog.h"

using namespace locomod::deploy;

TEST_CASE("the watchdog calls a sensor silent after its limit, invalid when it carries NaN", "[sensor_watchdog]") {
  const SensorWatchdog w(0.025);
  CHECK(w.judge("imu", 0, 0, true, 1.0).reason == "imu never heard from");
  CHECK(w.judge("imu", 3, 0.98, true, 1.0).fresh());
  const SensorVerdict late = w.judge("imu", 3, 0.97, true, 1.0);
  CHECK(late.health == SensorVerdict::Health::Silent);
  CHECK(late.reason == "imu silent for 0.030 s (limit 0.025 s)");
  const SensorVerdict nan = w.judge("range", 3, 0.99, false, 1.0);
  CHECK(nan.health == SensorVerdict::Health::Invalid);
  CHECK(nan.reason == "range message carries NaN");
}
