#include <catch2/catch.hpp>

#include "core/behaviour.h"

using namespace locomod;

TEST_CASE("a behaviour finds its parameters by name, and only the base is a base") {
  Behaviour b;
  b.kind = "primitive";
  b.params = {{"gain", 1.5, "signal per radian"}, {"w_distance", 5.0, "reward per metre"}};
  CHECK(b.param_index("gain") == 0);
  CHECK(b.param_index("w_distance") == 1);
  CHECK(b.param_index("Gain") == -1);
  CHECK_FALSE(b.is_base());
  b.kind = "base";
  CHECK(b.is_base());
  CHECK(behaviour_sensors() == std::vector<std::string>{"imu", "range"});
}
