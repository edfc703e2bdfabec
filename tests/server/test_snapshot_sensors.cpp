#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "server/deploy/snapshot_sensors.h"

using namespace locomod::deploy;

TEST_CASE("a snapshot's sensors are counted and judged fresh, silent or invalid", "[snapshot_sensors]") {
  SensorSnapshot s;
  const SensorWatchdog w(0.1);
  CHECK(messages_heard("imu", s) == 0);
  CHECK(judge_sensor(w, "imu", "imu on /imu", s, 0).health == SensorVerdict::Health::Silent);
  s.imu.count = 3;
  s.imu.received_s = 1.0;
  s.range.count = 1;
  s.range.received_s = 1.0;
  s.range.value = std::numeric_limits<double>::infinity();  // nothing in range is a reading
  CHECK(messages_heard("imu", s) == 3);
  CHECK(messages_heard("range", s) == 1);
  CHECK(judge_sensor(w, "imu", "imu on /imu", s, 1.05).fresh());
  CHECK(judge_sensor(w, "range", "range on /range", s, 1.05).fresh());
  const SensorVerdict late = judge_sensor(w, "imu", "imu on /imu", s, 1.5);
  CHECK_FALSE(late.fresh());
  CHECK(late.reason.find("imu on /imu") != std::string::npos);
  s.imu.value.orientation.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
  CHECK(judge_sensor(w, "imu", "imu", s, 1.05).health == SensorVerdict::Health::Invalid);
  s.imu.value.orientation.coeffs().setZero();  // not a rotation
  CHECK(judge_sensor(w, "imu", "imu", s, 1.05).health == SensorVerdict::Health::Invalid);
  s.range.value = std::nan("");
  CHECK(judge_sensor(w, "range", "range", s, 1.05).health == SensorVerdict::Health::Invalid);
}
