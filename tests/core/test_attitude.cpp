#include <catch2/catch.hpp>

#include <cmath>

#include "core/attitude.h"

using namespace locomod;

namespace {

Eigen::Matrix3d rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

TEST_CASE("wrap_angle maps any angle into the half-open interval from -pi to pi", "[attitude]") {
  CHECK(wrap_angle(M_PI) == Approx(M_PI));
  CHECK(wrap_angle(-M_PI) == Approx(M_PI));
  CHECK(wrap_angle(3 * M_PI / 2) == Approx(-M_PI / 2));
  CHECK(wrap_angle(0.3) == Approx(0.3));
}

TEST_CASE("attitude_of recovers roll, pitch and yaw of a z-y-x rotation", "[attitude]") {
  const Attitude a = attitude_of(rotation(0.1, -0.2, 2.5));
  CHECK(a.roll == Approx(0.1));
  CHECK(a.pitch == Approx(-0.2));
  CHECK(a.yaw == Approx(2.5));
  CHECK(tilt_of(rotation(0.3, 0, 1.0)) == Approx(0.3));
}

TEST_CASE("the heading error is the yaw minus the target heading, wrapped", "[attitude]") {
  CHECK(heading_error(0.2, 0.5) == Approx(-0.3));
  CHECK(heading_error(3.0, -3.0) == Approx(6.0 - 2 * M_PI));
}

TEST_CASE("YawUnwrapper carries the yaw on across the jump at pi", "[attitude]") {
  YawUnwrapper unwrap;
  CHECK(unwrap(3.0) == Approx(3.0));
  CHECK(unwrap(-3.0) == Approx(2 * M_PI - 3.0));  // turned on by 0.28 rad, not back by 6
  CHECK(unwrap(-2.5) == Approx(2 * M_PI - 2.5));
}
