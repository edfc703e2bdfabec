#include <catch2/catch.hpp>

#include "core/home.h"
#include "server/deploy/learned_on.h"

using namespace locomod;

TEST_CASE("the sets of a controller learned on another robot are named, and refused unless allowed", "[learned_on]") {
  const std::string quad = locomod_home() + "/weights/quad/base.json";
  const ControllerSpec spec = read_controller_spec(quad, {locomod_home() + "/weights/morf/obstacle.json"});
  const std::vector<std::string> other = deploy::sets_of_other_robots(spec, "morf");
  REQUIRE(other.size() == 1);
  CHECK(other[0] == quad + " (base, learned on 'quad')");
  CHECK(deploy::sets_of_other_robots(spec, "quad").size() == 1);  // the module is MORF's
  CHECK_THROWS_WITH(deploy::require_learned_on(spec, "morf", false),
                    Catch::Contains("refusing to run on robot 'morf'") && Catch::Contains(quad) &&
                        Catch::Contains("--allow-other-robot"));
  CHECK_NOTHROW(deploy::require_learned_on(spec, "morf", true));
  CHECK_NOTHROW(deploy::require_learned_on(read_controller_spec(locomod_home() + "/weights/morf/primitive.json", {}),
                                           "morf", false));
}
