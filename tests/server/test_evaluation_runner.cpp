#include <catch2/catch.hpp>

#include <algorithm>

#include "evaluation_test_support.h"
#include "server/evaluation/evaluation_csv.h"
#include "server/evaluation/evaluation_report.h"
#include "server/evaluation/evaluation_runner.h"
#include "server/execution/local_pool.h"

using namespace locomod;

namespace {

struct RunnerFixture {
  test::TempDir dir{"runner"};
  RunnerFixture() { test::write_weight_files(dir.path()); }
  EvalPlan plan(const nlohmann::json& j) { return parse_eval_plan(j, "plan.json", dir.path()); }
};

}  // namespace

TEST_CASE("two scenes x two sweep values x three seeds give 12 rollouts, in plan order") {
  RunnerFixture f;
  const EvalPlan plan = f.plan(test::twelve_rollout_plan());
  LocalPool pool(test::plugins(), 2);
  size_t calls = 0;
  const std::vector<EvalRollout> r =
      run_evaluation(plan, pool, [&](size_t done, size_t total, const EvalRollout&) {
        ++calls;
        CHECK(done == calls);
        CHECK(total == 12);
      });
  REQUIRE(r.size() == 12);
  CHECK(calls == 12);
  for (size_t i = 0; i < r.size(); ++i) {
    CHECK(r[i].case_index == i / 6);
    CHECK(r[i].point == (i / 3) % 2);
    CHECK(r[i].seed == 101 + i % 3);
    CHECK(r[i].failure == "");
    CHECK(r[i].metrics.steps == 60);  // 1 s at 60 Hz
  }
  const std::string csv = report_csv(plan, r);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 13);  // header + 12 rows
}

TEST_CASE("a stop_at_goal case ends each rollout at the goal, the others run their seconds") {
  RunnerFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j["controller"] = "weights/morf/base.json";  // the test weights' stance puts the body below the goal's z range
  j.erase("modules");
  // The goal region starts behind the robot, so the body is in it from the first step.
  const nlohmann::json at_start = {
      {"scene", "base"}, {"seconds", 1}, {"seeds", {1}}, {"set", {{"goal_distance", -0.5}}}};
  j["cases"] = {at_start, at_start};
  j["cases"][0]["name"] = "stops";
  j["cases"][0]["stop_at_goal"] = true;
  j["cases"][1]["name"] = "runs on";
  LocalPool pool(test::plugins(), 2);
  const std::vector<EvalRollout> r = run_evaluation(f.plan(j), pool);
  REQUIRE(r.size() == 2);
  CHECK(r[0].metrics.steps == 0);
  CHECK(r[0].metrics.reached_goal == 1);
  CHECK(r[0].metrics.duration_s == 0);
  CHECK(r[1].metrics.steps == 60);
  CHECK(r[1].metrics.reached_goal == 1);
}

TEST_CASE("the same plan twice gives identical report metrics, whatever the pool and batch size") {
  RunnerFixture f;
  const EvalPlan plan = f.plan(test::twelve_rollout_plan());
  LocalPool one(test::plugins(), 1), two(test::plugins(), 2);
  const std::vector<EvalRollout> a = run_evaluation(plan, one);
  const std::vector<EvalRollout> b = run_evaluation(plan, two, {}, 5);  // batches that split cases
  const nlohmann::json ja = report_json(plan, a, summarise(a), {}), jb = report_json(plan, b, summarise(b), {});
  CHECK(ja["rollouts"] == jb["rollouts"]);
  CHECK(ja["summary"] == jb["summary"]);
  // Seeds matter: the two seeds of one point did not measure the same.
  CHECK(ja["rollouts"][0]["metrics"] != ja["rollouts"][1]["metrics"]);
}

TEST_CASE("without and remove_at must name a module of the controller but a baseline may lack it") {
  RunnerFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j["cases"][1]["seeds"] = {1};
  j["cases"].erase(0);
  LocalPool pool(test::plugins(), 2);

  j["cases"][0]["without"] = {"posture"};
  CHECK_THROWS_WITH(run_evaluation(f.plan(j), pool), Catch::Contains("plan.json") &&
                                                                           Catch::Contains("cases[0].without[0]") &&
                                                                           Catch::Contains("posture"));
  j["cases"][0].erase("without");
  j["cases"][0]["remove_at"] = {{"posture", 0.5}};
  CHECK_THROWS_WITH(run_evaluation(f.plan(j), pool), Catch::Contains("cases[0].remove_at.posture"));

  j["cases"][0]["remove_at"] = {{"obstacle", 0.5}};
  j["baseline"] = "base.json";
  const std::vector<EvalRollout> r = run_evaluation(f.plan(j), pool);
  REQUIRE(r.size() == 4);  // 2 controllers x 2 points x 1 seed
  for (const EvalRollout& x : r) CHECK(x.failure == "");
}

TEST_CASE("a module removed mid-run drops its later schedule instead of failing the rollout") {
  RunnerFixture f;
  write_weight_set(f.dir.path() + "/high.json", test::module_weights("high"));
  test::write_json(f.dir.path() + "/controller.json",
                   {{"format", "locomod.controller"},
                    {"version", 1},
                    {"base", "base.json"},
                    {"modules", {{{"weights", "high.json"}, {"active", {{0.6, 0.8}}}}}}});
  const nlohmann::json j = {
      {"format", "locomod.eval"},
      {"version", 1},
      {"controller", "controller.json"},
      {"cases", {{{"scene", "base"}, {"seconds", 1}, {"seeds", {1}}, {"remove_at", {{"high", 0.5}}}}}}};
  LocalPool pool(test::plugins(), 1);
  const std::vector<EvalRollout> r = run_evaluation(f.plan(j), pool);
  REQUIRE(r.size() == 1);
  CHECK(r[0].failure == "");
}

TEST_CASE("rollouts of recorded seeds carry their recording, the others none") {
  RunnerFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j["cases"][0]["record"] = {102};
  LocalPool pool(test::plugins(), 2);
  const std::vector<EvalRollout> r = run_evaluation(f.plan(j), pool);
  size_t recorded = 0;
  for (const EvalRollout& x : r) {
    CHECK(bool(x.recording) == (x.case_index == 0 && x.seed == 102));
    if (!x.recording) continue;
    ++recorded;
    CHECK((*x.recording)["frames"].size() == 60);
  }
  CHECK(recorded == 2);  // one per sweep point
}

TEST_CASE("batches run only the rollouts not done yet, each batch of consecutive rollouts once") {
  RunnerFixture f;
  const EvalPlan plan = f.plan(test::twelve_rollout_plan());
  const EvaluationWork work = evaluation_work(plan);
  REQUIRE(work.rollouts().size() == 12);
  test::FakeExecutor executor;  // no physics: the tasks are what is checked here
  std::map<int, RolloutOutcome> done;
  for (int k : {0, 1, 2, 3, 4}) done[k] = RolloutOutcome{};  // batch 0 (k 0-4) finished before a restart
  std::vector<std::vector<int>> batches;
  CHECK(run_evaluation_batches("e1", work, executor, 5, done, [&](const std::vector<RolloutOutcome>& outcomes) {
    batches.emplace_back();
    for (const RolloutOutcome& o : outcomes) batches.back().push_back(o.k);
  }));
  std::sort(batches.begin(), batches.end());  // two batches run at once: either may end first
  CHECK(batches == std::vector<std::vector<int>>{{5, 6, 7, 8, 9}, {10, 11}});
  CHECK(done.size() == 12);
  CHECK(done.at(10).iteration == 2);  // the batch is the tasks' iteration

  std::atomic<bool> stop{true};
  std::map<int, RolloutOutcome> none;
  CHECK_FALSE(run_evaluation_batches("e2", work, executor, 5, none, {}, &stop));
  CHECK(none.empty());
}

TEST_CASE("replace puts a base set in the place of the base and a module set in the place of its module") {
  RunnerFixture f;
  WeightSet other_base = test::walking_weights();
  other_base.weights[0] = 0.123;
  write_weight_set(f.dir.path() + "/other_base.json", other_base);
  WeightSet other_obstacle = test::module_weights("obstacle");
  other_obstacle.weights[0] = 0.456;
  write_weight_set(f.dir.path() + "/other_obstacle.json", other_obstacle);
  nlohmann::json j = test::twelve_rollout_plan();
  j.erase("modules");
  j["controller"] = {{"controller", "base.json"},
                     {"modules", {"obstacle.json"}},
                     {"replace", {"other_base.json", "other_obstacle.json", "posture.json"}}};
  const EvaluationWork work = evaluation_work(f.plan(j));
  const ControllerSpec& c = work.setups[0].controller;
  CHECK(c.base.weights[0] == 0.123);
  REQUIRE(c.modules.size() == 2);  // obstacle replaced, posture added
  CHECK(c.modules[0].name == "obstacle");
  CHECK(c.modules[0].weights.weights[0] == 0.456);
  CHECK(c.modules[1].name == "posture");
}
