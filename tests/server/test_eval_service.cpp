#include <catch2/catch.hpp>

#include <filesystem>
#include <thread>

#include "core/home.h"
#include "core/json_intake.h"
#include "core/weight_set_io.h"
#include "evaluation_test_support.h"
#include "server/cluster/redis_executor.h"
#include "server/cluster/redis_worker.h"
#include "server/evaluation/evaluation_output.h"
#include "server/execution/local_pool.h"
#include "server/jobs/eval_service.h"
// Last: httplib brings glibc's <resolv.h>, whose macros break the Eigen headers above.
#include "process_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

/// report.json and report.csv of the plan as `locomod eval plan.json` makes them (run from
/// LOCOMOD_HOME): its rollouts on a local pool, its report written by the shared writer.
std::pair<std::string, std::string> reference_report(const nlohmann::json& plan_json, const std::string& dir) {
  const EvalPlan files = parse_eval_plan(plan_json, "plan.json", locomod_home());
  const EvalPlan written = parse_eval_plan(plan_json, "plan.json", names_as_written());
  LocalPool pool(test::plugins(), 2);
  write_evaluation_report(dir, written, run_evaluation(files, pool), plan_learning(files, written),
                          [](const std::string&) {});
  return {test::read_text(dir + "/report.json"), test::read_text(dir + "/report.csv")};
}

/// Forwards to another executor, counting the tasks and taking `delay` per call, so that a test
/// can stop a service between batches.
class CountingExecutor : public Executor {
 public:
  CountingExecutor(std::shared_ptr<Executor> inner, std::chrono::milliseconds delay)
      : inner_(std::move(inner)), delay_(delay) {}
  std::vector<RolloutOutcome> run(const std::string& id, const RolloutJob& job, const std::vector<RolloutTask>& tasks,
                                  const std::atomic<bool>* abandon) override {
    tasks_ += int(tasks.size());
    std::this_thread::sleep_for(delay_);
    return inner_->run(id, job, tasks, abandon);
  }
  void forget(const std::string& id) override { inner_->forget(id); }
  int workers() const override { return inner_->workers(); }
  std::atomic<int> tasks_{0};

 private:
  std::shared_ptr<Executor> inner_;
  std::chrono::milliseconds delay_;
};

JobServiceOptions job_options(const std::string& dir) {
  JobServiceOptions o;
  o.data_dir = dir;
  return o;
}

EvalServiceOptions eval_options(const std::string& dir, size_t batch = kEvalBatch) {
  EvalServiceOptions o;
  o.data_dir = dir;
  o.batch = batch;
  return o;
}

bool ends(EvalService& s, const std::string& id, JobStatus status, std::chrono::milliseconds timeout = 30000ms) {
  return test::eventually([&] { return s.get(id) && s.get(id)->status == status; }, timeout);
}

std::string report_of(const std::string& data, const std::string& id, const std::string& file = "report.json") {
  return test::read_text(data + "/evals/" + id + "/" + file);
}

/// The problems a refused plan lists, joined.
std::string refusal(EvalService& s, const nlohmann::json& plan) {
  try {
    s.submit(plan, "plan.json");
  } catch (const PlanError& e) {
    std::string all;
    for (const std::string& p : e.problems()) all += p + "\n";
    return all;
  }
  return "accepted";
}

}  // namespace

TEST_CASE("an evaluation through the service gives the report.json and report.csv of locomod eval", "[eval_service]") {
  test::TempDir dir("eval-service");
  const auto [json, csv] = reference_report(test::tree_plan(), dir.path() + "/reference");
  JobService jobs(job_options(dir.path() + "/data"), test::plugins(), std::make_shared<LocalPool>(test::plugins(), 2));
  std::vector<nlohmann::json> changes;
  std::mutex changes_mutex;
  EvalServiceOptions o = eval_options(dir.path() + "/data", 5);
  o.on_change = [&](const nlohmann::json& e) {
    std::lock_guard<std::mutex> lock(changes_mutex);
    changes.push_back(e);
  };
  EvalService evals(o, jobs);
  const std::string id = evals.submit(test::tree_plan(), "plan.json");
  CHECK(is_id(IdKind::eval, id));
  REQUIRE(ends(evals, id, JobStatus::done));
  CHECK(report_of(dir.path() + "/data", id) == json);
  CHECK(report_of(dir.path() + "/data", id, "report.csv") == csv);
  CHECK(evals.get(id)->done == 12);
  CHECK(evals.report_file(id, "report.html").has_value() ==
        std::filesystem::exists(dir.path() + "/reference/report.html"));
  const nlohmann::json listed = nlohmann::json::parse(report_of(dir.path() + "/data", id));
  REQUIRE(listed["recordings"].size() == 2);
  CHECK(evals.report_file(id, listed["recordings"][0]["file"]).has_value());
  CHECK_FALSE(evals.report_file(id, "recordings/../report.json").has_value());  // only what the report lists
  CHECK_FALSE(evals.report_file(id, "../locomod.db").has_value());

  // The store says done before the last change is told: wait for that too.
  REQUIRE(test::eventually([&] {
    std::lock_guard<std::mutex> lock(changes_mutex);
    return !changes.empty() && changes.back()["state"] == "done";
  }));
  std::lock_guard<std::mutex> lock(changes_mutex);
  REQUIRE(changes.size() >= 5);  // queued, running, a batch of 5, 5 and 2, done
  CHECK(changes.front()["state"] == "queued");
  CHECK(changes.back()["state"] == "done");
  CHECK(changes.back()["report"]["json"] == "/evals/" + id + "/report.json");
  for (size_t i = 1; i < changes.size(); ++i) CHECK(changes[i]["done"] >= changes[i - 1]["done"]);
}

TEST_CASE("an evaluation through Redis workers gives the same report.json", "[eval_service][redis]") {
  const std::string url = test::redis_for_tests(11);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  test::TempDir dir("eval-service");
  const std::string json = reference_report(test::tree_plan(), dir.path() + "/reference").first;
  std::atomic<bool> stop{false};
  ContextRunner runner(test::plugins());
  std::vector<std::thread> workers;
  for (const char* name : {"eval-w1", "eval-w2"})
    workers.emplace_back([&, name] {
      RedisWorkerOptions o;
      o.url = url;
      o.name = name;
      o.block_ms = 50;
      RedisWorker(o, runner).serve(stop);
    });
  {
    JobService jobs(job_options(dir.path() + "/data"), test::plugins(), std::make_shared<RedisExecutor>(url));
    EvalService evals(eval_options(dir.path() + "/data", 4), jobs);
    const std::string id = evals.submit(test::tree_plan(), "plan.json");
    REQUIRE(ends(evals, id, JobStatus::done));
    CHECK(report_of(dir.path() + "/data", id) == json);
  }
  stop = true;
  for (std::thread& t : workers) t.join();
}

TEST_CASE("an evaluation stopped between batches resumes with the next service and ends with the same report",
          "[eval_service]") {
  test::TempDir dir("eval-service");
  const std::string json = reference_report(test::tree_plan(), dir.path() + "/reference").first;
  const std::string data = dir.path() + "/data";
  std::string id;
  int first_tasks = 0;
  {
    auto executor = std::make_shared<CountingExecutor>(std::make_shared<LocalPool>(test::plugins(), 2), 200ms);
    JobService jobs(job_options(data), test::plugins(), executor);
    EvalService evals(eval_options(data, 2), jobs);
    id = evals.submit(test::tree_plan(), "plan.json");
    REQUIRE(test::eventually([&] { return evals.get(id)->done >= 4; }));
    // The service goes (as at a shutdown): the batch in flight is dropped, the committed stay.
    first_tasks = executor->tasks_;
  }
  EvalStore store(data + "/locomod.db");
  const int committed = store.get(id)->done;
  CHECK(committed >= 4);
  CHECK(committed < 12);
  CHECK(store.get(id)->status == JobStatus::running);

  auto executor = std::make_shared<CountingExecutor>(std::make_shared<LocalPool>(test::plugins(), 2), 0ms);
  JobService jobs(job_options(data), test::plugins(), executor);
  EvalService evals(eval_options(data, 2), jobs);
  REQUIRE(ends(evals, id, JobStatus::done));
  CHECK(executor->tasks_ == 12 - committed);  // only what was not committed runs again
  CHECK(first_tasks >= committed);
  CHECK(report_of(data, id) == json);
}

TEST_CASE("a bad plan is refused naming the field, and nothing is stored", "[eval_service]") {
  test::TempDir dir("eval-service");
  JobService jobs(job_options(dir.path() + "/data"), test::plugins(), std::make_shared<test::FakeExecutor>());
  EvalService evals(eval_options(dir.path() + "/data"), jobs);
  const auto with = [](const std::string& pointer, const nlohmann::json& value) {
    nlohmann::json p = test::tree_plan();
    p[nlohmann::json::json_pointer(pointer)] = value;
    return p;
  };
  using Catch::Contains;
  CHECK_THAT(refusal(evals, with("/controller", "/etc/passwd")), Contains("field 'controller'") && Contains("no file"));
  CHECK_THAT(refusal(evals, with("/controller", "weights/../../etc/passwd")), Contains("field 'controller'"));
  CHECK_THAT(refusal(evals, with("/modules/0", "docs/server.md")), Contains("field 'modules'"));
  CHECK_THAT(refusal(evals, with("/cases/0/scene", "environments/obstacle.json")),
             Contains("field 'cases[0].scene'") && Contains("no paths"));
  CHECK_THAT(refusal(evals, with("/robot", "robots/morf.json")), Contains("field 'robot'"));
  CHECK_THAT(refusal(evals, with("/controller", "job:0123456789abcdef")), Contains("no job '0123456789abcdef'"));
  CHECK_THAT(refusal(evals, with("/learning", {{{"label", "l"}, {"runs", {"/tmp"}}}})),
             Contains("field 'learning[0].runs[0]'"));
  CHECK_THAT(refusal(evals, with("/cases/0/set/plate_colour", 1)), Contains("field 'cases[0].set'") &&
                                                                     Contains("plate_colour") &&
                                                                     !Contains(locomod_home() + "/"));
  CHECK_THAT(refusal(evals, with("/cases/0/seeds", {{"from", 0}, {"count", 60000}})),
             Contains("field 'cases[0]'") && Contains("240000 rollouts, at most 100000"));
  CHECK_THAT(refusal(evals, with("/version", 2)), Contains("version"));
  CHECK(evals.list().empty());
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/data/evals"));
}

TEST_CASE("a plan names server jobs: job:<id> weights and curves, and evaluate this job with a plan",
          "[eval_service]") {
  test::TempDir dir("eval-service");
  const std::string data = dir.path() + "/data";
  JobService jobs(job_options(data), test::plugins(), std::make_shared<LocalPool>(test::plugins(), 2));
  EvalService evals(eval_options(data), jobs);
  const std::string job =
      jobs.submit(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 2, "rollouts": 2, "rollout_seconds": 0.5})"));
  REQUIRE(test::eventually([&] { return jobs.get(job)->status == JobStatus::done; }, 30000ms));

  nlohmann::json plain = test::tree_plan();
  plain.erase("modules");
  plain["cases"].erase(1);  // its remove_at needs the obstacle module
  nlohmann::json by_name = plain;
  by_name["controller"] = "job:" + job;
  by_name["learning"] = {{{"label", "the job"}, {"runs", {"job:" + job}}}};
  const std::string named = evals.submit(by_name, "plan.json");
  // The same job's weights put into the tree's base by "evaluate this job".
  const auto evaluated = evals.evaluate_job(job, plain);
  REQUIRE(evaluated);
  REQUIRE(ends(evals, named, JobStatus::done));
  REQUIRE(ends(evals, *evaluated, JobStatus::done));
  const nlohmann::json a = nlohmann::json::parse(report_of(data, named));
  const nlohmann::json b = nlohmann::json::parse(report_of(data, *evaluated));
  CHECK(a["controllers"][0]["path"] == "job:" + job);
  CHECK(b["controllers"][0]["replace"] == nlohmann::json::array({"job:" + job}));
  // Whose weights ran, by the job's id and name, for the report's controller table.
  const std::string name = jobs.get(job)->name;
  CHECK(a["controllers"][0]["jobs"] == nlohmann::json::parse(R"([{"id": ")" + job + R"(", "name": ")" + name +
                                                             R"(", "as": "controller"}])"));
  CHECK(b["controllers"][0]["jobs"] == nlohmann::json::parse(R"([{"id": ")" + job + R"(", "name": ")" + name +
                                                             R"(", "as": "replace"}])"));
  CHECK(a["rollouts"][0]["metrics"] == b["rollouts"][0]["metrics"]);  // the same weights ran
  REQUIRE(a["learning"].size() == 1);
  CHECK(a["learning"][0]["runs"][0]["folder"] == "job:" + job);
  CHECK(a["learning"][0]["reward_mean"].size() == 2);
  CHECK(a["learning"][0]["reward_mean"][1] == jobs.curve(job)[1]["mean"]);

  CHECK_FALSE(evals.evaluate_job("0123456789abcdef", plain));
  CHECK_THROWS_AS(evals.evaluate_job(job, "../README.md"), PlanError);
  CHECK_THROWS_AS(evals.evaluate_job(job, "weights/morf/base.json"), PlanError);  // not a plan folder
  const auto from_file = evals.evaluate_job(job, "plans/obstacle_height.json");
  REQUIRE(from_file);
  CHECK(evals.get(*from_file)->total == 120);
  CHECK(evals.cancel(*from_file));
  CHECK(evals.get(*from_file)->status == JobStatus::cancelled);
  CHECK(evals.remove(*from_file));
  CHECK_FALSE(evals.get(*from_file));
  CHECK(evals.remove(named));
  CHECK_FALSE(std::filesystem::exists(data + "/evals/" + named));
  CHECK_FALSE(evals.cancel(named));
}

TEST_CASE("the plans of plans are accepted except the one of what make run writes into out/",
          "[eval_service]") {
  test::TempDir dir("eval-service");
  JobService jobs(job_options(dir.path() + "/data"), test::plugins(), std::make_shared<test::FakeExecutor>());
  EvalService evals(eval_options(dir.path() + "/data"), jobs);
  int accepted = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(locomod_home() + "/plans")) {
    if (entry.path().extension() != ".json") continue;
    const std::string plan = std::filesystem::relative(entry.path(), locomod_home()).string();
    INFO(plan);
    const nlohmann::json j = read_json_file(entry.path().string());
    if (plan == "plans/base.json") {  // out/base/, which `make run` writes, is no folder a request may read
      CHECK_THROWS_WITH(evals.submit(j, plan), Catch::Contains("field 'controller'") && Catch::Contains("out/base"));
      continue;
    }
    evals.cancel(evals.submit(j, plan));  // their rollouts are not what this test is about
    ++accepted;
  }
  CHECK(accepted >= 20);
}
