#include <catch2/catch.hpp>

#include <cmath>

#include "deploy_test_support.h"
#include "server/deploy/command_intake.h"

using namespace locomod;
using namespace locomod::deploy;

TEST_CASE("a step's commands come from the terminal, the link and the joystick's buttons, each once",
          "[command_intake]") {
  CommandIntake intake(JoystickMap(JoystickMap::default_config({"obstacle", "posture"})));
  test::FakeRobotLink link;
  HeadingArbiter heading;
  intake.post("pause");
  link.commands = {"disable obstacle"};
  link.snapshot.joy.value.buttons = {0, 1};
  link.snapshot.joy.value.axes = {0.0f};
  link.snapshot.joy.count = 1;
  CHECK(intake.gather(link, link.snapshot, heading) ==
        std::vector<std::string>{"pause", "disable obstacle", "toggle posture"});
  CHECK(intake.gather(link, link.snapshot, heading).empty());  // the same joystick message: no new press
}

TEST_CASE("the joystick's axis and new heading messages go to the heading arbiter", "[command_intake]") {
  CommandIntake intake(JoystickMap(JoystickMap::default_config({})));
  test::FakeRobotLink link;
  HeadingArbiter heading;
  link.snapshot.heading.value = 0.5;
  link.snapshot.heading.count = 1;
  intake.gather(link, link.snapshot, heading);
  REQUIRE(heading.target(0));
  CHECK(*heading.target(0) == Approx(0.5));
  CHECK(heading.source() == HeadingArbiter::Source::Topic);
  link.snapshot.heading.value = std::nan("");  // clears the topic's target
  link.snapshot.heading.count = 2;
  intake.gather(link, link.snapshot, heading);
  CHECK_FALSE(heading.target(0));
  link.snapshot.joy.value.axes = {1.0f};
  link.snapshot.joy.count = 1;
  intake.gather(link, link.snapshot, heading);
  CHECK(heading.source() == HeadingArbiter::Source::Joystick);
  CHECK(heading.target(0));
}
