#include <catch2/catch.hpp>

#include <hiredis/hiredis.h>

#include "fake_runner.h"
#include "process_support.h"
#include "server/cluster/redis_executor.h"
#include "server/cluster/redis_protocol.h"
#include "server/training/training_run.h"

using namespace locomod;
using namespace std::chrono_literals;
namespace rp = locomod::redis_protocol;

namespace {

TrainingJob job_named(const std::string& name) {
  return parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 3, "rollouts": 5, "name": ")" + name + "\"}"),
                   "test", *test::plugins(), {});
}

/// Worker threads with a fake runner, serving until the object goes away.
struct Workers {
  Workers(const std::string& url, int n) {
    for (int i = 0; i < n; ++i) {
      RedisWorkerOptions o;
      o.url = url;
      o.name = "test-worker-" + std::to_string(i);
      o.block_ms = 50;
      workers.push_back(std::make_unique<RedisWorker>(o, runner));
    }
    for (auto& w : workers) threads.emplace_back([this, w = w.get()] { w->serve(stop); });
  }
  ~Workers() {
    stop = true;
    for (std::thread& t : threads) t.join();
  }
  test::FakeRunner runner;
  std::atomic<bool> stop{false};
  std::vector<std::unique_ptr<RedisWorker>> workers;
  std::vector<std::thread> threads;
};

}  // namespace

TEST_CASE("redis executor: workers run an iteration's tasks - outcomes come back in order", "[redis_executor]") {
  const std::string url = test::redis_for_tests(2);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisExecutor executor(url);
  Workers workers(url, 2);
  TrainingRun run("job-a", job_named("a"));
  const std::vector<RolloutTask> tasks = run.tasks();
  const std::vector<RolloutOutcome> out = executor.run("job-a", run.job(), tasks, nullptr);
  REQUIRE(out.size() == tasks.size());
  for (size_t k = 0; k < tasks.size(); ++k) {
    CHECK(out[k].k == int(k));
    CHECK(out[k].reward.total == test::fake_outcome(tasks[k]).reward.total);
  }
  CHECK(workers.runner.runs == 5);
  CHECK(test::eventually([&] { return executor.workers() == 2; }));
  RedisConnection redis(url);
  CHECK(redis.command({"EXISTS", rp::results_key("job-a", 0)})->integer == 0);  // collected and cleaned up
  executor.forget("job-a");
  CHECK(redis.command({"EXISTS", rp::job_key("job-a")})->integer == 0);
}

TEST_CASE("redis executor: results already stored are reused, not run again", "[redis_executor]") {
  const std::string url = test::redis_for_tests(3);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisExecutor executor(url);
  TrainingRun run("job-b", job_named("b"));
  const std::vector<RolloutTask> tasks = run.tasks();
  // As if a worker finished rollout 3 just before the server crashed.
  RedisConnection redis(url);
  rp::Result r{test::fake_outcome(tasks[3]), "earlier", 0.1};
  redis.command({"HSET", rp::results_key("job-b", 0), "3", rp::encode(r)});
  Workers workers(url, 1);
  const std::vector<RolloutOutcome> out = executor.run("job-b", run.job(), tasks, nullptr);
  CHECK(out.size() == 5);
  CHECK(workers.runner.runs == 4);
}

TEST_CASE("redis executor: abandon returns early - forgotten jobs' tasks are dropped by workers", "[redis_executor]") {
  const std::string url = test::redis_for_tests(4);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisExecutor executor(url);
  TrainingRun run("job-c", job_named("c"));
  std::atomic<bool> abandon{false};
  // Abandoned once its tasks are on the stream, i.e. while it waits for workers that never come:
  // run() must then return (a run that ignored the flag would hang the test until its timeout).
  std::thread canceller([&] {
    RedisConnection watcher(url);
    test::eventually([&] { return watcher.command({"XLEN", rp::kTasks})->integer > 0; });
    abandon = true;
  });
  CHECK(executor.run("job-c", run.job(), run.tasks(), &abandon).empty());  // no worker ever came
  canceller.join();
  executor.forget("job-c");
  Workers workers(url, 1);
  RedisConnection redis(url);
  CHECK(test::eventually([&] { return redis.command({"XLEN", rp::kTasks})->integer == 0; }));
  CHECK(workers.runner.runs == 0);
}

TEST_CASE("redis executor: a job no worker can build fails with the worker's reason", "[redis_executor]") {
  const std::string url = test::redis_for_tests(5);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisExecutor executor(url);
  Workers workers(url, 1);
  TrainingRun run("job-d", job_named("unbuildable"));
  CHECK_THROWS_WITH(executor.run("job-d", run.job(), run.tasks(), nullptr),
                    Catch::Contains("test-worker-0") && Catch::Contains("no such plugin"));
}

TEST_CASE("redis executor: heartbeats list each worker with its last beat, and whether it still counts", "[redis_executor]") {
  const std::string url = test::redis_for_tests(2);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisExecutor executor(url);
  CHECK(executor.heartbeats().empty());
  const double before = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  Workers workers(url, 2);
  {
    // A worker that stopped beating long ago: listed, but not alive.
    RedisConnection redis(url);
    redis.command({"ZADD", rp::kWorkers, std::to_string(static_cast<long long>(before * 1000) - 2 * rp::kWorkerTtlMs), "gone"});
  }
  const std::vector<WorkerHeartbeat> beats = executor.heartbeats();
  REQUIRE(beats.size() == 3);
  int alive = 0;
  for (const WorkerHeartbeat& w : beats) {
    if (w.name == "gone") {
      CHECK_FALSE(w.alive);
      CHECK(w.last_seen < before - 20);
    } else {
      CHECK(w.alive);
      CHECK(w.last_seen >= before - 1);
      ++alive;
    }
  }
  CHECK(alive == 2);
  CHECK(beats.back().name == "gone");  // most recent first
  CHECK(executor.workers() == 2);
}
