#include <catch2/catch.hpp>

#include "sim/recorder.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

TEST_CASE("a recorder gets one frame per control step with every link and the sensors", "[recorder]") {
  Controller c(WeightSet{});
  Recorder rec;
  RolloutOptions o;
  o.seconds = 0.5;
  o.recorder = &rec;
  run_rollout(robot_model("morf"), test::flat_scene(), c, o);
  const nlohmann::json j = rec.to_json();
  CHECK(j["frames"].size() == 30);
  CHECK(j["links"].size() == 19);
  CHECK(j["frames"][0]["poses"].size() == 19);
  CHECK(j["frames"][0]["poses"][0].size() == 7);
  CHECK(j["frames"][29]["t"].get<double>() == Approx(29.0 / 60));
  CHECK(j["frames"][0]["sensors"]["foot_contact"].size() == 6);
  CHECK(j["links"][0]["shapes"][0]["type"] == "box");
}
