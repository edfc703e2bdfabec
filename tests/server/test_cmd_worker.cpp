// End to end: `locomod serve --redis` with two `locomod worker` processes, one killed mid-task.
#include <catch2/catch.hpp>

#include <fstream>

#include <hiredis/hiredis.h>

#include "core/weight_set_io.h"
#include "evaluation_test_support.h"
#include "process_support.h"
#include "server/cluster/redis_protocol.h"
#include "server/jobs/api_client.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;
namespace rp = locomod::redis_protocol;

namespace {

const char* const kJob = R"({"behaviour": "base", "iterations": 6, "rollouts": 8, "rollout_seconds": 4, "seed": 5})";

/// Tasks delivered to `consumer` and not acknowledged.
long long pending_of(RedisConnection& redis, const std::string& consumer) {
  const RedisReply r = redis.command({"XPENDING", rp::kTasks, rp::kGroup, "-", "+", "100", consumer});
  return static_cast<long long>(r->elements);
}

/// Freezes `victim` until it is caught holding an unacknowledged task (then it stays frozen).
bool catch_holding_a_task(test::Child& victim, RedisConnection& redis) {
  for (int attempt = 0; attempt < 500; ++attempt) {
    kill(victim.pid(), SIGSTOP);
    if (pending_of(redis, "victim") > 0) return true;
    kill(victim.pid(), SIGCONT);
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

}  // namespace

TEST_CASE("worker: two Redis workers, one killed holding a task - the job ends bit-identical to train",
          "[cmd_worker][e2e]") {
  const std::string url = test::redis_for_tests(10);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  test::TempDir dir("workers");
  const std::string job_file = dir.path() + "/job.json";
  std::ofstream(job_file) << kJob;
  REQUIRE(test::run_locomod({"train", job_file, "--out", dir.path() + "/ref", "--quiet"}, dir.path() + "/train.log") == 0);

  const int port = test::free_port();
  test::Child server({"serve", "--listen", "127.0.0.1:" + std::to_string(port), "--data", dir.path() + "/data",
                      "--redis", url},
                     dir.path() + "/serve.log");
  REQUIRE(test::wait_for_server(port));
  const std::vector<std::string> worker_args = {"worker", "--redis", url, "--claim-after", "1", "--name"};
  auto args = [&](const std::string& name) {
    std::vector<std::string> a = worker_args;
    a.push_back(name);
    return a;
  };
  test::Child victim(args("victim"), dir.path() + "/victim.log");
  test::Child survivor(args("survivor"), dir.path() + "/survivor.log");

  ApiClient api("http://127.0.0.1:" + std::to_string(port), "");
  const std::string id = api.post("/jobs", kJob)["id"];
  REQUIRE(test::eventually([&] { return api.get("/jobs/" + id)["iteration"].get<int>() >= 2; }, 60s));

  // Freeze the victim until it is caught holding an unacknowledged task, then kill it.
  RedisConnection redis(url);
  REQUIRE(catch_holding_a_task(victim, redis));
  const int iteration_at_kill = api.get("/jobs/" + id)["iteration"];
  victim.kill_now();
  INFO("victim killed during iteration " << iteration_at_kill);

  REQUIRE(test::eventually([&] { return api.get("/jobs/" + id)["state"] == "done"; }, 60s));
  CHECK(pending_of(redis, "victim") == 0);  // its task was re-claimed by the survivor
  for (const char* kind : {"latest", "best_mean", "best_max"}) {
    INFO(kind);
    const WeightSet ref = read_weight_set(dir.path() + "/ref/" + kind + ".json");
    const WeightSet got = weight_set_from_json(api.get("/jobs/" + id + "/weights/" + kind), kind);
    CHECK(got.weights == ref.weights);
    CHECK(got.provenance.reward == ref.provenance.reward);
  }
  CHECK(api.get("/jobs/" + id + "/curve")["curve"].size() == 6);
  CHECK(survivor.stop(SIGTERM) == 0);
}

TEST_CASE("worker: an evaluation on two Redis workers, one killed holding a rollout - locomod eval's report.json",
          "[cmd_worker][e2e]") {
  const std::string url = test::redis_for_tests(12);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  test::TempDir dir("workers-eval");
  nlohmann::json plan = test::tree_plan();
  plan["cases"][0]["seeds"] = {{"from", 101}, {"count", 6}};
  for (nlohmann::json& c : plan["cases"]) c["seconds"] = 3;  // 28 rollouts of 3 s
  const std::string plan_file = test::write_json(dir.path() + "/plan.json", plan);
  REQUIRE(test::run_locomod({"eval", plan_file, "--out", dir.path() + "/ref", "--workers", "2"},
                            dir.path() + "/eval.log") == 0);

  const int port = test::free_port();
  test::Child server({"serve", "--listen", "127.0.0.1:" + std::to_string(port), "--data", dir.path() + "/data",
                      "--redis", url},
                     dir.path() + "/serve.log");
  REQUIRE(test::wait_for_server(port));
  test::Child victim({"worker", "--redis", url, "--claim-after", "1", "--name", "victim"}, dir.path() + "/victim.log");
  test::Child survivor({"worker", "--redis", url, "--claim-after", "1", "--name", "survivor"},
                       dir.path() + "/survivor.log");
  ApiClient api("http://127.0.0.1:" + std::to_string(port), "");
  const std::string id = api.post("/evals?path=" + plan_file, plan.dump())["id"];
  RedisConnection redis(url);
  REQUIRE(catch_holding_a_task(victim, redis));
  victim.kill_now();

  REQUIRE(test::eventually([&] { return api.get("/evals/" + id)["state"] == "done"; }, 60s));
  CHECK(pending_of(redis, "victim") == 0);  // its rollout was re-claimed by the survivor
  httplib::Client client("127.0.0.1", port);
  CHECK(client.Get(("/evals/" + id + "/report.json").c_str())->body == test::read_text(dir.path() + "/ref/report.json"));
  CHECK(survivor.stop(SIGTERM) == 0);
}
