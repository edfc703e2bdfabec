#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "sim/robot_model.h"
#include "sim/servo.h"
#include "sim/world.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

std::vector<double> stance() {
  std::vector<double> q(18, 0.0);
  for (int leg = 0; leg < 6; ++leg) {
    q[3 * leg] = leg < 3 ? -0.3 : 0.3;
    q[3 * leg + 1] = 1.9;
    q[3 * leg + 2] = -0.5;
  }
  return q;
}

struct Hanging {
  World world;  // nothing to stand on
  JointServos servos{world};
  explicit Hanging(const RobotModel& robot = robot_model("morf")) : world(robot, Scene{}) {
    Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
    up.translation().z() = 1.0;
    world.reset_pose(up, {});
    world.hold_body(up);
    servos.sync();
  }
  double run(double seconds, double& max_speed) {
    max_speed = 0;
    for (int i = 0; i < std::lround(seconds / world.dt()); ++i) {
      servos.apply();
      world.step();
      for (int j = 0; j < 18; ++j) max_speed = std::max(max_speed, std::abs(world.joint_velocity(j)));
    }
    return seconds;
  }
  /// Commands the stance and gives the servos 1.5 s to reach it.
  void reach_stance() {
    servos.command(stance());
    double max_speed = 0;
    run(1.5, max_speed);
  }
  /// The fastest joint over the next 0.5 s: a PD that chatters at the step frequency keeps
  /// several rad/s at rest.
  double rest_speed() {
    double max_speed = 0;
    run(0.5, max_speed);
    return max_speed;
  }
};

}  // namespace

TEST_CASE("servos reach their targets in the air and then hold still, without chatter", "[servo]") {
  Hanging h;
  h.reach_stance();
  for (int j = 0; j < 18; ++j) CHECK(h.world.joint_position(j) == Approx(stance()[j]).margin(0.02));
  CHECK(h.rest_speed() < 0.05);
}

/// MORF at a physics rate of 180 Hz, its damping on the raw or the low-passed joint velocity.
RobotModel morf_at_180_hz(double velocity_filter_s) {
  RobotModel robot = robot_model("morf");
  robot.config.physics.rate_hz = 180;
  robot.config.servo.velocity_filter = velocity_filter_s;
  return robot;
}

TEST_CASE("at 180 Hz the raw-velocity damping chatters and a 2.4 ms velocity filter holds still", "[servo]") {
  // The CF-FT pair's coupled mode has about 1e-3 kg m^2 of inertia: kd 0.3 x 1/180 s over it is
  // past the explicit damping's bound (docs/simulation.md, "Servos").
  const RobotModel raw_model = morf_at_180_hz(0), filtered_model = morf_at_180_hz(0.0024);
  Hanging raw(raw_model), filtered(filtered_model);  // a World keeps a reference to its model
  raw.reach_stance();
  filtered.reach_stance();
  CHECK(raw.rest_speed() > 1.0);
  CHECK(filtered.rest_speed() < 0.05);
}

TEST_CASE("a large step moves at the servo's speed, not at once", "[servo]") {
  Hanging h;
  auto q = h.servos.targets();
  q[1] = 1.9;  // CF0 by 1.9 rad
  h.servos.command(q);
  double max_speed = 0;
  h.run(0.5, max_speed);
  const double limit = robot_model("morf").config.servo.max_speed;
  CHECK(h.world.joint_position(1) == Approx(limit * 0.5).margin(0.1));
}

TEST_CASE("servo latency delays each command by its steps, holding the start targets meanwhile") {
  World world{robot_model("morf"), Scene{}};
  JointServos servos(world, 1.0, 2);
  const std::vector<double> start = servos.targets(), a(18, 0.1), b(18, 0.2), c(18, 0.3);
  servos.command(a);
  CHECK(servos.targets() == start);
  servos.command(b);
  CHECK(servos.targets() == start);
  servos.command(c);
  CHECK(servos.targets() == a);
  servos.command(c);
  CHECK(servos.targets() == b);
  JointServos prompt(world);
  prompt.command(a);
  CHECK(prompt.targets() == a);
}
