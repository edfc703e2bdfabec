#include <catch2/catch.hpp>

#include "server/evaluation/evaluation_report.h"

using namespace locomod;

namespace {

EvalPlan two_case_plan() {
  EvalPlan plan;
  plan.path = "plan.json";
  plan.name = "p";
  plan.controller = {"with", "c.json", {}, {}};
  plan.baseline = EvalController{"without", "b.json", {}, {}};
  EvalCase a;
  a.name = "a";
  a.scene = "obstacle";
  a.seeds = {1, 2};
  a.sweep = {{"plate_height", {0.04, 0.05}}};
  EvalCase b;
  b.name = "b";
  b.scene = "base";
  b.seeds = {7};
  plan.cases = {a, b};
  return plan;
}

}  // namespace

TEST_CASE("report.json carries every rollout and the summary, labelled") {
  const EvalPlan plan = two_case_plan();
  std::vector<EvalRollout> r;
  r.push_back({0, 0, 1, 2, {}, "", {}});
  r.back().metrics.reached_goal = 1;
  r.push_back({1, 1, 0, 7, {}, "physics blew up", {}});
  r.back().metrics.failed = 1;
  const nlohmann::json j = report_json(plan, r, summarise(r), {});
  CHECK(j["format"] == "locomod.eval-report");
  CHECK(j["controllers"][1]["label"] == "without");
  CHECK(j["cases"][0]["points"].size() == 2);
  REQUIRE(j["rollouts"].size() == 2);
  CHECK(j["rollouts"][0]["point"]["plate_height"] == 0.05);
  CHECK(j["rollouts"][0]["success"] == true);
  CHECK(j["rollouts"][1]["controller"] == "without");
  CHECK(j["rollouts"][1]["case"] == "b");
  CHECK(j["rollouts"][1]["failure"] == "physics blew up");
  REQUIRE(j["summary"].size() == 2);
  CHECK(j["summary"][0]["success_rate"] == 1.0);
  REQUIRE(j["summary"][0]["success_ci95"].size() == 2);
  CHECK(j["summary"][0]["success_ci95"][0].get<double>() == Approx(0.2065).margin(5e-4));  // 1/1
  CHECK(j["summary"][0]["success_ci95"][1] == 1.0);
  CHECK(j["summary"][1]["success_ci95"][0] == 0.0);
  CHECK(j["summary"][1]["failed"] == 1);
  CHECK(j["summary"][1]["metrics"]["distance_m"]["mean"].is_null());  // NaN: no valid rollout
  CHECK_FALSE(j["cases"][0].contains("exact"));  // reports of sampled cases stay as they were
}

TEST_CASE("report.json marks a case whose rates are exact") {
  EvalPlan plan = two_case_plan();
  plan.cases[1].exact = true;
  const nlohmann::json j = report_json(plan, {}, {}, {});
  CHECK_FALSE(j["cases"][0].contains("exact"));
  CHECK(j["cases"][1]["exact"] == true);
}

TEST_CASE("report.json lists the recorded rollouts and their files") {
  EvalPlan plan = two_case_plan();
  plan.cases[0].record = {2};
  std::vector<EvalRollout> r;
  r.push_back({0, 0, 1, 2, {}, "", std::make_shared<const nlohmann::json>()});
  r.push_back({1, 0, 1, 2, {}, "", std::make_shared<const nlohmann::json>()});
  r.push_back({0, 1, 0, 7, {}, "", {}});
  const nlohmann::json j = report_json(plan, r, summarise(r), {});
  CHECK(j["cases"][0]["record"] == nlohmann::json({2}));
  REQUIRE(j["recordings"].size() == 2);
  CHECK(j["recordings"][0]["controller"] == "with");
  CHECK(j["recordings"][1]["controller"] == "without");
  CHECK(j["recordings"][0]["point"]["plate_height"] == 0.05);
  CHECK(j["recordings"][0]["seed"] == 2);
  CHECK(j["recordings"][0]["file"] == "recordings/a-plate_height_0.05-with-2.json");
  CHECK(j["recordings"][1]["replay"] == "recordings/a-plate_height_0.05-without-2.html");
}

TEST_CASE("report.json names the jobs whose weights a controller ran, as file or replacement, and no others") {
  EvalPlan plan = two_case_plan();
  plan.controller = {"with", "job:job-00000000000000a1", {}, {"weights/morf/obstacle.json", "job:job-00000000000000b2"}};
  const WeightJobs jobs = {{"job:job-00000000000000a1", {{"id", "job-00000000000000a1"}, {"name", "base run"}}},
                           {"job:job-00000000000000b2", {{"id", "job-00000000000000b2"}, {"name", ""}}}};
  const nlohmann::json j = report_json(plan, {}, {}, {}, jobs);
  CHECK(j["controllers"][0]["jobs"] == nlohmann::json::parse(R"([
    {"id": "job-00000000000000a1", "name": "base run", "as": "controller"},
    {"id": "job-00000000000000b2", "name": "", "as": "replace"}])"));
  CHECK_FALSE(j["controllers"][1].contains("jobs"));  // the baseline's file is no job
  CHECK_FALSE(report_json(plan, {}, {}, {})["controllers"][0].contains("jobs"));  // `locomod eval` knows no jobs
}
