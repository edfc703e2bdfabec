#include <catch2/catch.hpp>

#include <cmath>

#include "deploy_test_support.h"
#include "server/deploy/monotonic_clock.h"
#include "server/deploy/sensor_faults.h"

using namespace locomod;
using namespace locomod::deploy;

TEST_CASE("sensor faults parse, or say what was expected", "[sensor_faults]") {
  const SensorFault f = parse_sensor_fault("imu-nan@3:3.5");
  CHECK(f.kind == SensorFault::Kind::ImuNan);
  CHECK(f.from_s == 3);
  CHECK(f.to_s == 3.5);
  CHECK(parse_sensor_fault("silent@2").to_s > 1e100);
  CHECK_THROWS_WITH(parse_sensor_fault("melt@2"), Catch::Contains("kind is silent, imu-silent"));
  CHECK_THROWS_WITH(parse_sensor_fault("silent@3:2"), Catch::Contains("must end after it starts"));
  CHECK_THROWS_WITH(parse_sensor_fault("silent"), Catch::Contains("expected KIND@FROM"));
  CHECK_THROWS_WITH(parse_sensor_fault("silent@-1"), Catch::Contains("not a time in seconds"));
}

TEST_CASE("faults silence or spoil exactly the readings of their time", "[sensor_faults]") {
  test::FakeSimLink link;
  FaultInjector faults({parse_sensor_fault("imu-silent@1:2"), parse_sensor_fault("imu-nan@3:4"),
                        parse_sensor_fault("silent@5")},
                       1.0 / 60);
  for (double t : {0.5, 1.5, 3.5, 5.5}) faults.publish(link, RobotReadings{}, t);
  REQUIRE(link.published.size() == 4);
  CHECK(link.published[0].publish_imu);
  CHECK(link.published[0].orientation.coeffs().allFinite());
  CHECK_FALSE(link.published[1].publish_imu);
  CHECK(link.published[1].publish_range);
  CHECK(link.published[2].publish_imu);
  CHECK(std::isnan(link.published[2].orientation.w()));
  CHECK_FALSE(link.published[3].publish_imu);
  CHECK_FALSE(link.published[3].publish_range);
  CHECK_FALSE(link.published[3].publish_joints);
}

TEST_CASE("a silencing fault starts one period after the last reading sent, a NaN one when it goes out",
          "[sensor_faults]") {
  test::FakeSimLink link;
  const double period = 0.5;
  FaultInjector silent({parse_sensor_fault("silent@1")}, period);
  silent.publish_timed(link, RobotReadings{}, 0.5);
  CHECK(silent.fault_wall_s() < 0);
  const double last_sent = monotonic_now_s();
  silent.publish_timed(link, RobotReadings{}, 1.0);
  CHECK(silent.fault_wall_s() >= last_sent + period - 1e-3);
  CHECK(silent.fault_wall_s() <= monotonic_now_s() + period);

  FaultInjector nan({parse_sensor_fault("imu-nan@1")}, 100.0);  // a period far longer than the test
  nan.publish_timed(link, RobotReadings{}, 0.5);
  nan.publish_timed(link, RobotReadings{}, 1.0);
  CHECK(nan.fault_wall_s() > 0);
  CHECK(nan.fault_wall_s() <= monotonic_now_s());
}
