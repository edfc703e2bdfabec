#include <catch2/catch.hpp>

#include "core/gait_module.h"
#include "core/json_intake.h"
#include "core/weight_set_io.h"
#include "server/execution/local_pool.h"
#include "server/jobs/campaign_service.h"
#include "server/jobs/campaign_store.h"
#include "server/jobs/eval_service.h"
#include "server_test_support.h"
// Last: httplib brings glibc's <resolv.h>, whose macros break the Eigen headers above.
#include "process_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

JobServiceOptions options(const std::string& dir) {
  JobServiceOptions o;
  o.data_dir = dir;
  o.max_running = 2;
  return o;
}
nlohmann::json job(const std::string& behaviour) {
  return {{"behaviour", behaviour}, {"iterations", 6}, {"rollouts", 4}, {"seed", 3}};
}
/// base -> (module, damped gait) -> a module job starting from the damped gait.
const nlohmann::json kCampaign = {
    {"format", "locomod.campaign"},
    {"version", 1},
    {"name", "chain"},
    {"steps",
     {{{"id", "base"}, {"job", job("base")}},
      {{"id", "obstacle"}, {"job", job("obstacle")}, {"with", {{"base", "@base"}}}},
      {{"id", "gait"}, {"damped_gait", {{"base", "@base"}, {"damping", 0.5}, {"behaviour", "wall"}}}},
      {{"id", "wall"}, {"job", job("wall")}, {"with", {{"base", "@base"}, {"initial", "@gait"}, {"modules", {"@obstacle"}}}}}}}};

/// An evaluation step "big" after a one-iteration base job, running `plan` on its weights.
nlohmann::json campaign_evaluating(nlohmann::json plan) {
  plan["format"] = "locomod.eval";
  plan["version"] = 1;
  plan["controller"] = "@base";
  return {{"format", "locomod.campaign"},
          {"version", 1},
          {"name", "big"},
          {"steps",
           {{{"id", "base"}, {"job", {{"behaviour", "base"}, {"iterations", 1}, {"rollouts", 2}, {"rollout_seconds", 0.5}}}},
            {{"id", "big"}, {"eval", plan}}}}};
}

bool ends(CampaignService& c, const std::string& id, const std::string& state) {
  return test::eventually([&] { return c.status(id)->at("state") == state; }, 20000ms);
}
std::string best_of(JobService& jobs, const std::string& campaign, const std::string& step) {
  return test::read_text(*jobs.weights_file(step_job_id(campaign, step), "best_mean"));
}

}  // namespace

TEST_CASE("campaign service: steps become jobs once their inputs are done, with those inputs inline",
          "[campaign_service]") {
  test::TempDir dir("campaigns");
  auto executor = std::make_shared<test::FakeExecutor>();
  JobService jobs(options(dir.path()), test::plugins(), executor);
  CampaignService campaigns(jobs, dir.path());
  const std::string id = campaigns.submit(kCampaign);
  REQUIRE(ends(campaigns, id, "done"));
  const nlohmann::json status = *campaigns.status(id);
  CHECK(status["steps_done"] == 4);
  for (const auto& s : status["steps"]) CHECK(s["state"] == "done");
  CHECK(jobs.list().size() == 3);  // the damped gait is computed, not trained
  for (const JobSummary& j : jobs.list()) {  // each job names the campaign and step that made it
    CHECK(j.campaign == id);
    CHECK(j.id == step_job_id(id, j.step));
  }

  // The wall job is the one its inputs' files make: trained here with the same outcomes, it
  // ends with the same weights.
  const nlohmann::json base = nlohmann::json::parse(best_of(jobs, id, "base"));
  const WeightSet gait = damped_gait_module(weight_set_from_json(base, "base"), 0.5, "wall");
  nlohmann::json wall = job("wall");
  wall["base"] = base;
  wall["initial"] = to_json(gait);
  wall["modules"] = {nlohmann::json::parse(best_of(jobs, id, "obstacle"))};
  TrainingRun run("ref", parse_job(wall, "test", *test::plugins(), {}));
  while (!run.finished()) {
    std::vector<RolloutOutcome> out;
    for (const RolloutTask& t : run.tasks()) out.push_back(test::fake_outcome(t));
    run.complete(out);
  }
  CHECK(weight_set_from_json(nlohmann::json::parse(best_of(jobs, id, "wall")), "wall").weights ==
        run.best_mean().weights);
}

TEST_CASE("campaign service: a restarted server finishes a campaign with the same files and no job twice",
          "[campaign_service]") {
  test::TempDir whole("campaigns"), parts("campaigns");
  std::string reference;
  {
    JobService jobs(options(whole.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
    CampaignService campaigns(jobs, whole.path());
    const std::string id = campaigns.submit(kCampaign);
    REQUIRE(ends(campaigns, id, "done"));
    reference = id;
  }
  std::string id;
  {
    JobService jobs(options(parts.path()), test::plugins(), std::make_shared<test::FakeExecutor>(2ms));
    CampaignService campaigns(jobs, parts.path());
    id = campaigns.submit(kCampaign);
    REQUIRE(test::eventually([&] { return campaigns.status(id)->at("steps")[1]["state"] == "running"; }));
  }  // stops mid-campaign: the module job is unfinished
  JobService jobs(options(parts.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  CampaignService campaigns(jobs, parts.path());
  REQUIRE(ends(campaigns, id, "done"));
  CHECK(jobs.list().size() == 3);
  for (const char* step : {"base", "obstacle", "wall"})
    CHECK(best_of(jobs, id, step) == test::read_text(whole.path() + "/weights/" + step_job_id(reference, step) +
                                                     "/best_mean.json"));
}

TEST_CASE("campaign service: a bad campaign is refused with its problems, unknown ids are not found",
          "[campaign_service]") {
  test::TempDir dir("campaigns");
  JobService jobs(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  CampaignService campaigns(jobs, dir.path());
  nlohmann::json bad = kCampaign;
  bad["steps"][1]["with"]["base"] = "@nothing";
  bad["steps"][0]["job"] = "jobs/morf/obstacle.json";
  try {
    campaigns.submit(bad);
    FAIL("accepted");
  } catch (const JobError& e) {
    std::string all;
    for (const std::string& p : e.problems()) all += p + "\n";
    CHECK_THAT(all, Catch::Contains("names no step 'nothing'"));
    CHECK_THAT(all, Catch::Contains("carries its files inline"));
  }
  CHECK(campaigns.list().empty());
  CHECK_FALSE(campaigns.status("0123456789abcdef"));
  CHECK_FALSE(campaigns.cancel("0123456789abcdef"));
}

TEST_CASE("campaign service: cancel stops the campaign's jobs and delete removes them", "[campaign_service]") {
  test::TempDir dir("campaigns");
  JobService jobs(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>(5ms));
  CampaignService campaigns(jobs, dir.path());
  const std::string id = campaigns.submit(kCampaign);
  REQUIRE(test::eventually([&] { return campaigns.status(id)->at("steps")[0]["state"] == "running"; }));
  REQUIRE(campaigns.cancel(id));
  const nlohmann::json status = *campaigns.status(id);
  CHECK(status["state"] == "cancelled");
  CHECK(status["steps"][0]["state"] == "cancelled");
  CHECK(status["steps"][1]["state"] == "skipped");
  REQUIRE(campaigns.remove(id));
  CHECK_FALSE(campaigns.status(id));
  CHECK(jobs.list().empty());
}

TEST_CASE("step job ids are fixed by the campaign and the step, in the form of job ids", "[campaign_service]") {
  const std::string campaign = "campaign-0123456789abcdef";
  CHECK(step_job_id(campaign, "b") == step_job_id(campaign, "b"));
  CHECK(step_job_id(campaign, "b") != step_job_id(campaign, "c"));
  CHECK(is_id(IdKind::job, step_job_id(campaign, "wall-hold")));
  CHECK_FALSE(is_id(IdKind::job, step_eval_id(campaign, "wall-hold")));
  CHECK(is_id(IdKind::eval, step_eval_id(campaign, "wall-hold")));
  // A campaign stored before ids had kinds finds its steps' jobs under their old bare ids.
  // (The id the step had before, FNV-1a of "0123456789abcdef/wall-hold".)
  CHECK(step_job_id("0123456789abcdef", "wall-hold") == "b33e05ca5be4d83c");
}

TEST_CASE("campaign service: an evaluation step runs on the eval service with the job's best weights",
          "[campaign_service]") {
  test::TempDir dir("campaigns");
  JobService jobs(options(dir.path()), test::plugins(), std::make_shared<LocalPool>(test::plugins(), 2));
  EvalServiceOptions eo;
  eo.data_dir = dir.path();
  EvalService evals(eo, jobs);
  CampaignService campaigns(jobs, dir.path(), &evals);
  const nlohmann::json plan = {
      {"format", "locomod.eval"},
      {"version", 1},
      {"name", "walk"},
      {"controller", "@base"},
      {"cases", {{{"name", "flat"}, {"scene", "base"}, {"seconds", 0.5}, {"seeds", {1, 2}}}}}};
  const std::string id = campaigns.submit(
      {{"format", "locomod.campaign"},
       {"version", 1},
       {"steps",
        {{{"id", "base"}, {"job", {{"behaviour", "base"}, {"iterations", 1}, {"rollouts", 2}, {"rollout_seconds", 0.5}}}},
         {{"id", "walk"}, {"eval", plan}}}}});
  REQUIRE(ends(campaigns, id, "done"));
  const nlohmann::json walk = campaigns.status(id)->at("steps")[1];
  CHECK(walk["kind"] == "eval");
  CHECK(walk["eval"] == step_eval_id(id, "walk"));
  const auto report = evals.report_file(walk["eval"], "report.json");
  REQUIRE(report);
  CHECK(read_json_file(*report)["rollouts"].size() == 2);
}

TEST_CASE("campaign service: an evaluation step too big to run is refused with the campaign, naming its field",
          "[campaign_service]") {
  test::TempDir dir("campaigns");
  JobService jobs(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  EvalServiceOptions eo;
  eo.data_dir = dir.path();
  EvalService evals(eo, jobs);
  CampaignService campaigns(jobs, dir.path(), &evals);
  // The audit's: 100 cases x 100,000 seeds, each case within the seed limit.
  nlohmann::json cases = nlohmann::json::array();
  for (int i = 0; i < 100; ++i)
    cases.push_back({{"name", "c" + std::to_string(i)}, {"scene", "base"}, {"seeds", {{"from", 0}, {"count", 100000}}}});
  try {
    campaigns.submit(campaign_evaluating({{"cases", cases}}));
    FAIL("accepted");
  } catch (const JobError& e) {
    REQUIRE(e.problems().size() == 1);
    CHECK_THAT(e.problems()[0], Catch::Contains("field 'steps[1].eval.cases': 10000000 rollouts in all, at most 100000"));
  }
  CHECK(campaigns.list().empty());
  CHECK(jobs.list().empty());
}

TEST_CASE("campaign service: a stored step that cannot run fails with its reason and the server goes on",
          "[campaign_service]") {
  test::TempDir dir("campaigns");
  // 4 x 56 sweep values (9.8 M points): stored by a server with no limits, read by one with them.
  // The parameters are no scene's: were the plan built before its cost is checked, the step
  // would fail on them (or take the server's memory).
  nlohmann::json set = nlohmann::json::object();
  for (const char* p : {"a", "b", "c", "d"})
    for (int i = 0; i < 56; ++i) set[p].push_back(i);
  const nlohmann::json file = campaign_evaluating({{"cases", {{{"scene", "base"}, {"seeds", {1}}, {"set", set}}}}});
  CampaignStore(dir.path() + "/locomod.db").create("00000000000000aa", "big", file);
  JobService jobs(options(dir.path()), test::plugins(), std::make_shared<LocalPool>(test::plugins(), 2));
  EvalServiceOptions eo;
  eo.data_dir = dir.path();
  EvalService evals(eo, jobs);
  CampaignService campaigns(jobs, dir.path(), &evals);
  REQUIRE(ends(campaigns, "00000000000000aa", "failed"));
  const nlohmann::json status = *campaigns.status("00000000000000aa");
  CHECK(status["steps"][0]["state"] == "done");
  CHECK(status["steps"][1]["state"] == "failed");
  CHECK_THAT(status["steps"][1]["error"].get<std::string>(), Catch::Contains("9834496 sweep points"));
  CHECK_THAT(status["error"].get<std::string>(), Catch::StartsWith("step 'big': "));
  CHECK_THAT(status["error"].get<std::string>(), Catch::Contains("rollouts, at most 100000"));
  // Alive: a campaign within the limits still runs to the end.
  const std::string ok = campaigns.submit(campaign_evaluating(
      {{"cases", {{{"scene", "base"}, {"seconds", 0.5}, {"seeds", {1}}}}}}));
  CHECK(ends(campaigns, ok, "done"));
}
