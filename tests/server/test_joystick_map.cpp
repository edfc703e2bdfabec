#include <catch2/catch.hpp>

#include <cmath>

#include "server/deploy/joystick_map.h"

using namespace locomod;
using namespace locomod::deploy;

TEST_CASE("a joystick's buttons send their command once per press, its axis steers", "[joystick_map]") {
  JoystickConfig c;
  c.heading_axis = 1;
  c.buttons = {"", "toggle posture", "pause"};
  JoystickMap j(c);
  CHECK(j.pressed({{0, 0}, {0, 1, 0}}) == std::vector<std::string>{"toggle posture"});
  CHECK(j.pressed({{0, 0}, {0, 1, 1}}) == std::vector<std::string>{"pause"});  // button 1 still held
  CHECK(j.pressed({{0, 0}, {1, 0, 0}}).empty());                               // button 0 sends nothing
  CHECK_FALSE(j.steering({{0.9f, 0.05f}, {}}));  // within the dead zone
  CHECK(*j.steering({{0.0f, -1.0f}, {}}) == Approx(-M_PI / 2));
  CHECK_FALSE(j.steering({{0.5f}, {}}));  // no such axis
}

TEST_CASE("a joystick mapping refuses a command that does not parse, naming the button", "[joystick_map]") {
  JoystickConfig c;
  c.buttons = {"stop", "jump"};
  CHECK_THROWS_WITH(JoystickMap(c), Catch::Contains("joystick button 1: unknown command 'jump'"));
  CHECK(JoystickMap::default_config({"obstacle", "posture"}).buttons ==
        std::vector<std::string>{"toggle obstacle", "toggle posture"});
}
