#include <catch2/catch.hpp>

#include "evaluation_test_support.h"
#include "server/execution/rollout_service.h"
#include "sim/scene_loader.h"

using namespace locomod;

TEST_CASE("a scored rollout runs a copy of its controller and scores it by every behaviour", "[rollout_service]") {
  test::TempDir dir("rollout-service");
  test::write_weight_files(dir.path());
  const sim::RobotModel& robot = sim::robot_model("morf");
  const AssembledController prototype =
      make_controller(read_controller_spec(dir.path() + "/base.json", {dir.path() + "/obstacle.json"}),
                      *test::plugins(), robot.layout);
  const sim::Scene scene = sim::load_scene("obstacle", {}, robot.scene_variables());
  sim::RolloutOptions options;
  options.seconds = 1;
  options.seed = 5;
  const ScoredRollout a = run_scored_rollout(prototype, robot, scene, options);
  const ScoredRollout b = run_scored_rollout(prototype, robot, scene, options);  // the prototype is unchanged
  CHECK(a.failure.empty());
  CHECK(a.metrics.distance_m == b.metrics.distance_m);
  REQUIRE(a.rewards.size() == 2);
  CHECK(a.rewards[0].first == "base");
  CHECK(a.reward_of("obstacle") == &a.rewards[1].second);
  CHECK(a.reward_of("posture") == nullptr);
  const nlohmann::json j = rewards_json(a);
  CHECK(j["obstacle"]["total"].get<double>() == a.rewards[1].second.total);
  CHECK(j["obstacle"]["terms"].size() == a.rewards[1].second.terms.size());
}
