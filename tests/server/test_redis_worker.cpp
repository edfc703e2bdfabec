#include <catch2/catch.hpp>

#include <hiredis/hiredis.h>

#include "fake_runner.h"
#include "process_support.h"
#include "server/cluster/redis_executor.h"
#include "server/cluster/redis_protocol.h"
#include "server/training/training_run.h"

using namespace locomod;
namespace rp = locomod::redis_protocol;

namespace {

/// Publishes a tiny job and adds one task of it to the stream; returns the task.
RolloutTask publish(RedisConnection& redis, const std::string& job_id, int k) {
  const TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 2, "rollouts": 3})"),
                                    "test", *test::plugins(), {});
  redis.command({"SET", rp::job_key(job_id), to_json(job).dump()});
  TrainingRun run(job_id, job);
  const RolloutTask task = run.tasks()[k];
  redis.command({"XADD", rp::kTasks, "*", "task", to_json(task).dump()});
  return task;
}

RedisWorkerOptions options(const std::string& url, const std::string& name, int claim_after_ms = 60000) {
  RedisWorkerOptions o;
  o.url = url;
  o.name = name;
  o.claim_after_ms = claim_after_ms;
  o.block_ms = 50;
  return o;
}

}  // namespace

TEST_CASE("redis worker: runs a task, stores its keyed result, acknowledges it", "[redis_worker]") {
  const std::string url = test::redis_for_tests(6);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisConnection redis(url);
  ensure_consumer_group(redis);
  const RolloutTask task = publish(redis, "j1", 1);
  test::FakeRunner runner;
  RedisWorker worker(options(url, "w1"), runner);
  CHECK(worker.step());
  const rp::Result r = rp::decode_result(
      reply_text(redis.command({"HGET", rp::results_key("j1", 0), "1"}).get()), "test");
  CHECK(r.outcome.reward.total == test::fake_outcome(task).reward.total);
  CHECK(r.worker == "w1");
  CHECK(reply_text(redis.command({"LPOP", rp::done_key("j1", 0)}).get()) == "1");
  CHECK(redis.command({"XPENDING", rp::kTasks, rp::kGroup})->element[0]->integer == 0);
  CHECK(redis.command({"ZSCORE", rp::kWorkers, "w1"})->type == REDIS_REPLY_STRING);
  CHECK_FALSE(worker.step());  // nothing left
}

TEST_CASE("redis worker: a task left by a dead worker is re-claimed after the timeout", "[redis_worker]") {
  const std::string url = test::redis_for_tests(7);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisConnection redis(url);
  ensure_consumer_group(redis);
  publish(redis, "j2", 2);
  // A consumer takes the task and dies before acknowledging it.
  redis.command({"XREADGROUP", "GROUP", rp::kGroup, "dead", "COUNT", "1", "STREAMS", rp::kTasks, ">"});
  test::FakeRunner runner;
  RedisWorker worker(options(url, "alive", 200), runner);
  CHECK(test::eventually([&] {
    worker.step();
    return runner.runs == 1;
  }));
  CHECK(redis.command({"HEXISTS", rp::results_key("j2", 0), "2"})->integer == 1);
  CHECK(redis.command({"XPENDING", rp::kTasks, rp::kGroup})->element[0]->integer == 0);
}

TEST_CASE("redis worker: done twice is harmless - ended jobs and malformed tasks are dropped", "[redis_worker]") {
  const std::string url = test::redis_for_tests(8);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisConnection redis(url);
  ensure_consumer_group(redis);
  publish(redis, "j3", 0);
  publish(redis, "j3", 0);  // the same task twice, as after a re-claim
  test::FakeRunner runner;
  RedisWorker worker(options(url, "w3"), runner);
  CHECK(worker.step());
  CHECK(worker.step());
  CHECK(runner.runs == 1);  // the second copy found the result already there
  CHECK(redis.command({"HLEN", rp::results_key("j3", 0)})->integer == 1);

  publish(redis, "gone", 0);
  redis.command({"DEL", rp::job_key("gone")});
  redis.command({"XADD", rp::kTasks, "*", "task", "{not json"});
  CHECK(worker.step());
  CHECK(worker.step());
  CHECK(runner.runs == 1);
  CHECK(redis.command({"XLEN", rp::kTasks})->integer == 0);
  CHECK(redis.command({"XPENDING", rp::kTasks, rp::kGroup})->element[0]->integer == 0);
}

TEST_CASE("redis worker: takes the next task with the result and hands it back when stopped", "[redis_worker]") {
  const std::string url = test::redis_for_tests(9);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisConnection redis(url);
  ensure_consumer_group(redis);
  publish(redis, "j4", 0);
  publish(redis, "j4", 1);
  test::FakeRunner first_runner, second_runner;
  RedisWorker first(options(url, "first"), first_runner);
  CHECK(first.step());
  // The second task is in hand: pending on this worker, no longer readable by others.
  CHECK(redis.command({"XPENDING", rp::kTasks, rp::kGroup})->element[0]->integer == 1);
  const std::atomic<bool> stop{true};
  CHECK(first.serve(stop) == 1);
  // Handed back as a fresh entry: another worker runs it at once, not after claim_after_ms.
  CHECK(redis.command({"XPENDING", rp::kTasks, rp::kGroup})->element[0]->integer == 0);
  RedisWorker second(options(url, "second"), second_runner);
  CHECK(second.step());
  CHECK(second_runner.runs == 1);
  CHECK(redis.command({"HLEN", rp::results_key("j4", 0)})->integer == 2);
  CHECK(redis.command({"XLEN", rp::kTasks})->integer == 0);
}
