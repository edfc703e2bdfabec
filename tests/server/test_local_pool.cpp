#include <catch2/catch.hpp>

#include "server/execution/local_pool.h"
#include "server/training/training_run.h"
#include "server_test_support.h"

using namespace locomod;

namespace {
TrainingJob short_job() {
  return parse_job(nlohmann::json::parse(R"({"behaviour": "base", "rollouts": 6, "rollout_seconds": 0.5})"), "test",
                   *test::plugins(), {});
}
}  // namespace

TEST_CASE("local pool: outcomes come back in task order, the same for any thread count", "[local_pool]") {
  TrainingRun run("pool", short_job());
  const std::vector<RolloutTask> tasks = run.tasks();
  LocalPool one(test::plugins(), 1), two(test::plugins(), 2);
  const std::vector<RolloutOutcome> a = one.run("pool", run.job(), tasks, nullptr);
  const std::vector<RolloutOutcome> b = two.run("pool", run.job(), tasks, nullptr);
  REQUIRE(a.size() == tasks.size());
  REQUIRE(b.size() == tasks.size());
  for (size_t k = 0; k < tasks.size(); ++k) {
    CHECK(a[k].k == int(k));
    CHECK(a[k].failure.empty());
    CHECK(a[k].reward.total == b[k].reward.total);  // a rollout does not depend on its thread
  }
}

TEST_CASE("local pool: an abandoned run drops the tasks not yet started", "[local_pool]") {
  TrainingRun run("pool", short_job());
  LocalPool pool(test::plugins(), 1);
  std::atomic<bool> abandon{true};
  // With the flag already set at most the rollout a worker picked up first is run.
  CHECK(pool.run("pool", run.job(), run.tasks(), &abandon).size() <= 1);
  abandon = false;
  CHECK(pool.run("pool", run.job(), run.tasks(), &abandon).size() == 6);  // the pool still works
}
