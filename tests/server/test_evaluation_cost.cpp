#include <catch2/catch.hpp>

#include <filesystem>

#include "core/json_intake.h"

#include "evaluation_test_support.h"
#include "recording_test_support.h"
#include "server/evaluation/evaluation_cost.h"
#include "server/evaluation/evaluation_html.h"
#include "server/evaluation/evaluation_plan.h"
#include "server/evaluation/evaluation_replay.h"

using namespace locomod;

namespace {

/// `values` numbers 0.01, 0.02, ...
nlohmann::json values(int n) {
  nlohmann::json v = nlohmann::json::array();
  for (int i = 0; i < n; ++i) v.push_back(0.01 * (i + 1));
  return v;
}

/// One case swept over `params` parameters of `n` values each: n^params points.
nlohmann::json swept_plan(int params, int n) {
  nlohmann::json plan = test::twelve_rollout_plan();
  nlohmann::json set = nlohmann::json::object();
  for (int p = 0; p < params; ++p) set["p" + std::to_string(p)] = values(n);
  plan["cases"] = {{{"scene", "obstacle"}, {"seconds", 1}, {"seeds", {1}}, {"set", set}}};
  return plan;
}

}  // namespace

TEST_CASE("eval cost: the arithmetic counts what the parsed plan runs", "[evaluation_cost]") {
  test::TempDir dir("cost");
  test::write_weight_files(dir.path());
  nlohmann::json j = test::twelve_rollout_plan();
  j["cases"][1]["record"] = {101};
  const EvalCost cost = eval_plan_cost(j);
  const EvalPlan plan = parse_eval_plan(j, "plan.json", dir.path());
  size_t rollouts = 0;
  for (const EvalCase& c : plan.cases) rollouts += plan.controllers().size() * c.points().size() * c.seeds.size();
  CHECK(cost.rollouts == double(rollouts));
  CHECK(cost.rollouts == 12);
  CHECK(cost.sim_seconds == 12);  // 1 s each
  CHECK(cost.recording_bytes == 2 * recording_bytes(1));  // seed 101 at both plate heights

  nlohmann::json phases = j;
  phases["cases"][1]["seeds"] = {{"every_start_phase", true}};  // 300 seeds x 2 points
  phases["cases"][1].erase("record");
  CHECK(eval_plan_cost(phases).rollouts == 6 + 600);
  CHECK(parse_eval_plan(phases, "plan.json", dir.path()).cases[1].seeds.size() == 300);

  j["baseline"] = "base.json";
  CHECK(eval_plan_cost(j).rollouts == 24);
  j["cases"][0]["seconds"] = 3;
  CHECK(eval_plan_cost(j).sim_seconds == 2 * 6 * 3 + 12);
}

TEST_CASE("eval cost: a sweep of 9.8 million points is counted, not built, and refused naming its case",
          "[evaluation_cost]") {
  const nlohmann::json plan = swept_plan(4, 56);  // the audit's 3 kB plan
  CHECK(plan.dump().size() < 4000);
  CHECK(eval_plan_cost(plan).rollouts == 56.0 * 56 * 56 * 56);
  const auto problem = eval_cost_problem(plan, EvalLimits{});
  REQUIRE(problem);
  CHECK_THAT(*problem, Catch::StartsWith("field 'cases[0]': 1 controller x 9834496 sweep points x 1 seeds"));
  CHECK_THAT(*problem, Catch::Contains("at most 100000 (--max-eval-rollouts)"));
  CHECK_THAT(*eval_cost_problem(plan, EvalLimits{}, "steps[2].eval."), Catch::StartsWith("field 'steps[2].eval.cases[0]'"));
  // A sweep far beyond 2^64 points is still a finite number, refused the same way.
  CHECK(eval_cost_problem(swept_plan(20, 1000), EvalLimits{}).has_value());
  // Many cases each within the limit: the plan as a whole names "cases".
  nlohmann::json many = test::twelve_rollout_plan();
  many["cases"] = nlohmann::json::array();
  for (int i = 0; i < 100; ++i)
    many["cases"].push_back({{"scene", "base"}, {"name", std::to_string(i)}, {"seeds", {{"from", 0}, {"count", 100000}}}});
  CHECK_THAT(*eval_cost_problem(many, EvalLimits{}), Catch::StartsWith("field 'cases': 10000000 rollouts in all"));
}

TEST_CASE("eval cost: simulated seconds and recording bytes have limits of their own", "[evaluation_cost]") {
  nlohmann::json plan = swept_plan(1, 10);
  plan["cases"][0]["seconds"] = 3600;
  EvalLimits limits;
  CHECK_FALSE(eval_cost_problem(plan, limits));
  limits.sim_seconds = 10 * 3600 - 1;
  CHECK_THAT(*eval_cost_problem(plan, limits), Catch::Contains("36000 simulated seconds, at most 35999 (--max-eval-sim-seconds)"));
  plan["cases"][0]["record"] = {1};
  limits = EvalLimits{};
  limits.recording_bytes = 10 * recording_bytes(3600) - 1;
  const std::string problem = *eval_cost_problem(plan, limits);
  CHECK_THAT(problem, Catch::StartsWith("field 'cases[0]': 1 controller x 10 sweep points x 1 recorded seeds x "));
  CHECK_THAT(problem, Catch::Contains("bytes of recordings"));
  CHECK_THAT(problem, Catch::Contains("(--max-recording-bytes)"));
}

TEST_CASE("eval cost: fields of the wrong shape count as one and leave the refusal to the parser",
          "[evaluation_cost]") {
  CHECK(eval_plan_cost(nlohmann::json::array()).rollouts == 0);
  CHECK(eval_plan_cost({{"cases", "many"}}).rollouts == 0);
  const nlohmann::json odd = {{"cases",
                               {42,
                                {{"seeds", {{"count", -5}}}, {"set", {{"a", nlohmann::json::array()}, {"b", 0.3}}}},
                                {{"seeds", "all"}, {"seconds", -1}, {"record", "yes"}}}}};
  const EvalCost c = eval_plan_cost(odd);
  CHECK(c.rollouts == 3);
  CHECK(c.sim_seconds == 18);
  CHECK(c.recording_bytes == 0);
}

TEST_CASE("eval cost: a real recording and its replay page stay under the estimate", "[evaluation_cost]") {
  const double seconds = 1;
  const nlohmann::json recording = test::short_recording(seconds);
  const double file = double(recording.dump().size() + 1);
  CHECK(file < kRecordingBytesPerSecond * seconds);
  const ReplayAssets assets = load_replay_assets(default_web_folder());
  const double page = double(render_replay_html(recording, "r", "test", assets).size());
  // Three copies (the stored row, the file, the page's), the page's own code once.
  CHECK(2 * file + page <= recording_bytes(seconds));
  CHECK(page - file < kReplayPageBytes);
}

TEST_CASE("eval cost: every plan of plans fits the default limits", "[evaluation_cost]") {
  int plans = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/plans"))
    if (e.path().extension() == ".json") {
      ++plans;
      INFO(e.path().filename().string());
      CHECK_FALSE(eval_cost_problem(read_json_file(e.path().string()), EvalLimits{}));
    }
  CHECK(plans > 10);
}
