#include <catch2/catch.hpp>

#include "server/deploy/heading_arbiter.h"

using namespace locomod::deploy;

TEST_CASE("one heading rule: the topic until an operator speaks, the operator's until 'heading follow', the "
          "deflected joystick over both",
          "[heading_arbiter]") {
  HeadingArbiter h;
  CHECK_FALSE(h.target(0).has_value());
  h.topic(0.5);
  CHECK(*h.target(0) == 0.5);
  CHECK(h.source() == HeadingArbiter::Source::Topic);
  h.turn(1.0, 0.2);
  h.topic(0.5);
  CHECK(*h.target(0) == Approx(1.2));
  CHECK(std::string(source_name(h.source())) == "operator");
  h.joystick(-0.3);
  CHECK(*h.target(1.0) == Approx(0.7));
  CHECK(h.source() == HeadingArbiter::Source::Joystick);
  h.joystick(std::nullopt);  // released: the operator's heading again, not the topic's
  CHECK(*h.target(0) == Approx(1.2));
  h.off();
  CHECK_FALSE(h.target(0).has_value());
  h.follow();
  CHECK(*h.target(0) == 0.5);
  h.topic(std::nullopt);
  CHECK_FALSE(h.target(0).has_value());
  h.heading(3.0);
  CHECK(*h.target(-1) == 3.0);
}
