#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "server/deploy/frame_builder.h"
#include "sim/robot_model.h"

using namespace locomod;
using namespace locomod::deploy;

namespace {

SensorSnapshot facing(double yaw, double range) {
  SensorSnapshot s;
  s.imu.value.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  s.range.value = range;
  return s;
}

}  // namespace

TEST_CASE("a robot's frame: attitude, unwrapped yaw, heading error and the optic hit within the cut-off",
          "[frame_builder]") {
  const sim::RobotModel& morf = sim::robot_model("morf");
  FrameBuilder frames(morf);
  HeadingArbiter heading;
  SensorFrame f = frames.frame(facing(0.3, 0.05), 2.0, heading, true);
  CHECK(f.time_s == 2.0);
  CHECK(f.leg_count == 6);
  CHECK(f.yaw == Approx(0.3));
  CHECK(f.has_target == 0);
  CHECK_FALSE(frames.heading_error());
  REQUIRE(morf.optic_cutoff > 0.05);
  CHECK(f.optic_hit == 1);
  CHECK(f.optic_distance == 0.05);
  heading.heading(0.5);
  f = frames.frame(facing(0.3, std::numeric_limits<double>::infinity()), 2.1, heading, true);
  CHECK(f.has_target == 1);
  CHECK(f.heading_error == Approx(-0.2));
  REQUIRE(frames.heading_error());
  CHECK(*frames.heading_error() == Approx(-0.2));
  CHECK(f.optic_hit == 0);
  CHECK(f.optic_distance == morf.optic_cutoff);
  // Past +-pi the yaw goes on (a full turn is 2 pi more), the last yaw stays wrapped for `turn`.
  frames.frame(facing(3.1, 0.0), 2.2, heading, true);
  f = frames.frame(facing(-3.1, 0.0), 2.3, heading, false);
  CHECK(f.yaw == Approx(2 * M_PI - 3.1));
  CHECK(frames.last_yaw() == Approx(-3.1));
  CHECK(f.optic_hit == 0);  // a range that is not fresh sees nothing
}
