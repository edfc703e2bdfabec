// End to end: `locomod serve --redis` with two `locomod worker` processes, one killed mid-task.
#include <catch2/catch.hpp>

#include <fstream>

#include <hiredis/hiredis.h>

#include "core/weight_set_io.h"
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
  bool caught = false;
  for (int attempt = 0; attempt < 500 && !caught; ++attempt) {
    kill(victim.pid(), SIGSTOP);
    caught = pending_of(redis, "victim") > 0;
    if (!caught) {
      kill(victim.pid(), SIGCONT);
      std::this_thread::sleep_for(2ms);
    }
  }
  REQUIRE(caught);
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
