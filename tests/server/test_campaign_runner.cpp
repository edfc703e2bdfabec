#include <catch2/catch.hpp>

#include "core/json_intake.h"
#include "process_support.h"
#include "server/campaigns/campaign_runner.h"
#include "server/execution/local_pool.h"
#include "server_test_support.h"

using namespace locomod;
using test::plugins;
using test::read_text;

namespace {
const JobPaths kHome{{LOCOMOD_TEST_SOURCE_DIR}, false, ""};

nlohmann::json short_job(const std::string& behaviour, int iterations = 3) {
  return {{"behaviour", behaviour}, {"iterations", iterations}, {"rollouts", 4}, {"rollout_seconds", 0.5}, {"seed", 5}};
}
Campaign parse(nlohmann::json steps) {
  const nlohmann::json j = {{"format", "locomod.campaign"}, {"version", 1}, {"name", "t"}, {"steps", std::move(steps)}};
  return parse_campaign(j, "c.json", *plugins(), kHome, [](const std::string& p, JobPaths&) -> nlohmann::json {
    throw std::runtime_error(p);
  }, nullptr);
}
/// Counts iterations and step changes; can stop the run after a given number of iterations.
struct Recorder : CampaignProgress {
  int iterations = 0, stop_after = -1;
  std::atomic<bool> stop{false};
  std::vector<std::string> changes;
  void step_changed(const CampaignStep& s, StepState st, const std::string&) override {
    changes.push_back(s.id + " " + to_string(st));
  }
  void iteration_done(const CampaignStep&, const TrainingRun&, const IterationRecord&) override {
    if (++iterations == stop_after) stop = true;
  }
};

const nlohmann::json kChain = {{{"id", "base"}, {"job", short_job("base")}},
                               {{"id", "module"}, {"job", short_job("obstacle")}, {"with", {{"base", "@base"}}}}};
}  // namespace

TEST_CASE("a campaign passes each job's best weights on to the jobs that use them") {
  const Campaign c = parse(kChain);
  LocalPool pool(plugins(), 2);
  Recorder rec;
  test::TempDir dir("campaign");
  const std::string out = dir.path() + "/chain";
  const auto states = run_campaign(c, pool, *plugins(), {out, 0, {}}, rec);
  CHECK(states.at("base") == StepState::done);
  CHECK(states.at("module") == StepState::done);
  CHECK(rec.iterations == 6);
  const nlohmann::json module_job = read_json_file(out + "/module/job.json");
  CHECK(module_job["base"]["weights"] == read_json_file(out + "/base/best_mean.json")["weights"]);
  CHECK(read_json_file(out + "/campaign.json")["steps"][1]["state"] == "done");

  // The same module job trained on its own from the base's file gives the same weights.
  nlohmann::json alone = short_job("obstacle");
  alone["base"] = out + "/base/best_mean.json";
  const Campaign single = parse({{{"id", "module"}, {"job", alone}}});
  const std::string out2 = dir.path() + "/alone";
  run_campaign(single, pool, *plugins(), {out2, 0, {}}, rec);
  CHECK(read_text(out2 + "/module/best_mean.json") == read_text(out + "/module/best_mean.json"));
}

TEST_CASE("a job scored on held-out seeds passes on its best_holdout weights, not its best_mean") {
  nlohmann::json base = short_job("base");
  base["holdout"] = {{"seeds", {{"from", 9001}, {"count", 2}}}};
  const Campaign c = parse({{{"id", "base"}, {"job", base}},
                            {{"id", "module"}, {"job", short_job("obstacle")}, {"with", {{"base", "@base"}}}}});
  LocalPool pool(plugins(), 2);
  Recorder rec;
  test::TempDir dir("campaign");
  const std::string out = dir.path() + "/held";
  run_campaign(c, pool, *plugins(), {out, 0, {}}, rec);
  CHECK(step_output_file(out, *c.find("base")) == out + "/base/best_holdout.json");
  CHECK(step_output_file(out, *c.find("module")) == out + "/module/best_mean.json");
  const nlohmann::json module_job = read_json_file(out + "/module/job.json");
  CHECK(module_job["base"]["weights"] == read_json_file(out + "/base/best_holdout.json")["weights"]);
}

TEST_CASE("a stopped campaign continues where it stopped, bit for bit, and skips what is done") {
  const Campaign c = parse(kChain);
  LocalPool pool(plugins(), 2);
  test::TempDir dir("campaign");
  const std::string whole = dir.path() + "/whole", parts = dir.path() + "/parts";
  Recorder once;
  run_campaign(c, pool, *plugins(), {whole, 0, {}}, once);

  Recorder first;
  first.stop_after = 4;  // one iteration into the module
  const auto stopped = run_campaign(c, pool, *plugins(), {parts, 0, {}}, first, &first.stop);
  CHECK(stopped.at("base") == StepState::done);
  CHECK(stopped.at("module") == StepState::stopped);
  Recorder second;
  const auto finished = run_campaign(c, pool, *plugins(), {parts, 0, {}}, second);
  CHECK(finished.at("module") == StepState::done);
  CHECK(second.iterations == 2);  // the base was done, the module had one iteration of three
  CHECK(read_text(parts + "/module/best_mean.json") == read_text(whole + "/module/best_mean.json"));
  CHECK(read_text(parts + "/module/log.csv") == read_text(whole + "/module/log.csv"));
  Recorder third;
  run_campaign(c, pool, *plugins(), {parts, 0, {}}, third);
  CHECK(third.iterations == 0);
}

TEST_CASE("a failed step skips the steps that need it, the others still run") {
  nlohmann::json broken = short_job("base");
  broken["scene"] = "no_such_scene";
  const Campaign c = parse({{{"id", "broken"}, {"job", broken}},
                            {{"id", "needs-it"}, {"job", short_job("obstacle")}, {"with", {{"base", "@broken"}}}},
                            {{"id", "free"}, {"job", short_job("base", 1)}}});
  LocalPool pool(plugins(), 2);
  Recorder rec;
  test::TempDir dir("campaign");
  const std::string out = dir.path() + "/failed";
  const auto states = run_campaign(c, pool, *plugins(), {out, 0, {}}, rec);
  CHECK(states.at("broken") == StepState::failed);
  CHECK(states.at("needs-it") == StepState::skipped);
  CHECK(states.at("free") == StepState::done);
}

TEST_CASE("an evaluation step runs its plan on a step's output and writes the report there") {
  const nlohmann::json plan = {
      {"format", "locomod.eval"},
      {"version", 1},
      {"name", "walk"},
      {"controller", "@base"},
      {"cases", {{{"name", "flat"}, {"scene", "base"}, {"seconds", 0.5}, {"seeds", {1, 2}}}}}};
  const Campaign c = parse({{{"id", "base"}, {"job", short_job("base", 1)}}, {{"id", "walk"}, {"eval", plan}}});
  CHECK(c.steps[1].after == std::vector<std::string>{"base"});
  LocalPool pool(plugins(), 2);
  Recorder rec;
  test::TempDir dir("campaign");
  const std::string out = dir.path() + "/eval";
  const auto states = run_campaign(c, pool, *plugins(), {out, 0, {}}, rec);
  REQUIRE(states.at("walk") == StepState::done);
  const nlohmann::json report = read_json_file(step_output_file(out, c.steps[1]));
  CHECK(report["rollouts"].size() == 2);
  CHECK(report.dump().find("base/best_mean.json") != std::string::npos);  // the controller it ran
}
