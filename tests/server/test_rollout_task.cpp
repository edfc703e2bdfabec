#include <catch2/catch.hpp>

#include <set>

#include "server/execution/rollout_task.h"
#include "server/training/training_run.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

TrainingJob short_base_job() {
  return parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 1, "rollouts": 2, "rollout_seconds": 1.5})"),
                   "test", *test::plugins(), {});
}

}  // namespace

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

TEST_CASE("a rollout context draws a ranged scene parameter per rollout and refuses an unknown one", "[rollout_task]") {
  TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 1, "rollouts": 2,
      "rollout_seconds": 2, "scene": "posture", "scene_ranges": {"plate_height": [0.02, 0.06]}})"),
                              "test", *test::plugins(), {});
  const RolloutContext context(job, test::plugins());
  TrainingRun run("ranges", job);
  // Same weights, same seed, so only the drawn start differs from the fixed scene's.
  const RolloutTask task = run.tasks()[0];
  const RolloutOutcome drawn = context.run(task);
  REQUIRE(drawn.failure.empty());
  TrainingJob fixed = job;
  fixed.scene_ranges.clear();
  fixed.scene_params["plate_height"] = rollout_scene_params(job, task.seed).at("plate_height");
  CHECK(RolloutContext(fixed, test::plugins()).run(task).metrics.tilt_abs_mean_deg == drawn.metrics.tilt_abs_mean_deg);
  fixed.scene_params["plate_height"] = 0.04;
  CHECK(RolloutContext(fixed, test::plugins()).run(task).metrics.tilt_abs_mean_deg != drawn.metrics.tilt_abs_mean_deg);

  job.scene_ranges = {{"no_such_parameter", {0, 1}}};
  CHECK_THROWS_WITH(RolloutContext(job, test::plugins()), Catch::Contains("no_such_parameter"));
}

TEST_CASE("a rollout context runs the same task to the same outcome - bad weights fail the rollout, not the call",
          "[rollout_task]") {
  const TrainingJob job = short_base_job();
  const RolloutContext context(job, test::plugins());
  TrainingRun run("ctx", job);
  const RolloutTask task = run.tasks()[1];
  const RolloutOutcome a = context.run(task), b = context.run(task);
  REQUIRE(a.failure.empty());
  CHECK(a.k == 1);
  CHECK(a.reward.total == b.reward.total);
  CHECK(a.metrics.distance_m == b.metrics.distance_m);
  CHECK(a.metrics.duration_s == Approx(1.5).margin(0.02));
  CHECK_FALSE(a.reward.terms.empty());

  RolloutTask short_task = task;
  short_task.weights.resize(10);
  const RolloutOutcome bad = context.run(short_task);
  CHECK_THAT(bad.failure, Catch::Contains("10 weights, expected 60"));
}
