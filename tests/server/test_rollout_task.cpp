#include <catch2/catch.hpp>

#include <set>

#include "server/execution/rollout_task.h"

using namespace locomod;

TEST_CASE("rollout task and outcome survive JSON unchanged", "[rollout_task]") {
  const RolloutTask task{"job-7", 3, 5, {0.1, -0.25, 1e-9}, 0xFEDCBA9876543210ull};
  const RolloutTask back = rollout_task_from_json(nlohmann::json::parse(to_json(task).dump()));
  CHECK(back.job_id == task.job_id);
  CHECK(back.iteration == 3);
  CHECK(back.k == 5);
  CHECK(back.weights == task.weights);
  CHECK(back.seed == task.seed);  // all 64 bits: the seed decides the rollout

  RolloutOutcome o;
  o.iteration = 3;
  o.k = 5;
  o.reward.total = -0.5;
  o.reward.terms = {{"distance", 1.25}, {"slip", -1.75}};
  o.metrics.distance_m = 0.42;
  o.metrics.fell = 1;
  o.failure = "physics blew up";
  const RolloutOutcome ob = rollout_outcome_from_json(nlohmann::json::parse(to_json(o).dump()));
  CHECK(ob.reward.total == o.reward.total);
  CHECK(ob.reward.terms == o.reward.terms);
  CHECK(ob.metrics.distance_m == o.metrics.distance_m);
  CHECK(ob.metrics.fell == 1);
  CHECK(ob.failure == o.failure);
  CHECK(ob.rewards.is_null());  // a training outcome carries neither
  CHECK_FALSE(to_json(o).contains("recording"));

  o.rewards = {{"base", {{"total", 0.5}, {"terms", {{"distance", 0.5}}}}}};
  o.recording = {{"format", "locomod.recording"}, {"frames", {1, 2}}};
  const RolloutOutcome eval = rollout_outcome_from_json(nlohmann::json::parse(to_json(o).dump()));
  CHECK(eval.rewards == o.rewards);
  CHECK(eval.recording == o.recording);
}

TEST_CASE("a task without a required field is refused", "[rollout_task]") {
  nlohmann::json j = to_json(RolloutTask{"job", 0, 1, {0.0}, 9});
  j.erase("seed");
  CHECK_THROWS(rollout_task_from_json(j));
}

TEST_CASE("rollout seeds differ for every iteration and rollout and never change", "[rollout_task]") {
  std::set<uint64_t> seen;
  for (int i = 0; i < 50; ++i)
    for (int k = 0; k < 8; ++k) seen.insert(rollout_seed(1, i, k));
  CHECK(seen.size() == 400);
  CHECK(rollout_seed(1, 2, 3) == rollout_seed(1, 2, 3));
  CHECK(rollout_seed(1, 2, 3) != rollout_seed(2, 2, 3));
  CHECK(rollout_seed(1, 2, 3) != rollout_seed(1, 3, 2));
}

TEST_CASE("a rollout's scene parameters: the fixed ones, and each range drawn from its seed within the range",
          "[rollout_task]") {
  TrainingJob job;
  job.scene_params = {{"friction", 0.8}};
  job.scene_ranges = {{"start_y", {-0.1, 0.1}}, {"start_yaw", {5, 5}}};
  std::set<double> ys;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const std::map<std::string, double> p = rollout_scene_params(job, seed);
    REQUIRE(p.size() == 3);
    CHECK(p.at("friction") == 0.8);
    CHECK(p.at("start_yaw") == 5);
    CHECK(p.at("start_y") >= -0.1);
    CHECK(p.at("start_y") < 0.1);
    ys.insert(p.at("start_y"));
  }
  CHECK(ys.size() == 200);
  CHECK(*ys.begin() < -0.09);  // spread over the whole range, not one end of it
  CHECK(*ys.rbegin() > 0.09);
  CHECK(rollout_scene_params(job, 42) == rollout_scene_params(job, 42));
}
