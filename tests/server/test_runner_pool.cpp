#include <catch2/catch.hpp>

#include <atomic>
#include <mutex>
#include <set>
#include <vector>

#include "server/jobs/runner_pool.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

/// Work that runs until it is let go (or stopped), recording what the pool did with it.
struct Recorder {
  std::mutex mutex;
  std::vector<std::string> ran, left;
  std::atomic<bool> release{false};
  std::atomic<int> running{0};

  WorkRun run() {
    return [this](const std::string& id, const RunControl& control) -> std::optional<std::string> {
      {
        std::lock_guard<std::mutex> lock(mutex);
        ran.push_back(id);
      }
      ++running;
      while (!release && !control.stop) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      --running;
      return std::nullopt;
    };
  }
  LaneListeners listeners() {
    return {{}, [this](const std::string& kind, const std::string& id) {
              std::lock_guard<std::mutex> lock(mutex);
              left.push_back(kind + ":" + id);
            }};
  }
  size_t count_left() {
    std::lock_guard<std::mutex> lock(mutex);
    return left.size();
  }
};

}  // namespace

TEST_CASE("runner pool: each kind's work runs on its own lane, oldest first, and every lane hears it leave",
          "[runner_pool]") {
  RunnerPool pool;
  Recorder jobs, evals;
  RunnerPool::Lane job_lane = pool.add_lane("job", 1, 0, jobs.run(), jobs.listeners());
  RunnerPool::Lane eval_lane = pool.add_lane("eval", 1, 0, evals.run(), evals.listeners());
  pool.queue("job", "a");
  pool.queue("job", "b");
  pool.queue("job", "b");  // queued already: runs once
  pool.queue("eval", "a");  // the same id of another kind is other work
  REQUIRE(test::eventually([&] { return jobs.running == 1 && evals.running == 1; }));
  jobs.release = evals.release = true;
  REQUIRE(test::eventually([&] { return jobs.count_left() == 3 && evals.count_left() == 3; }));
  CHECK(jobs.ran == std::vector<std::string>{"a", "b"});
  CHECK(evals.ran == std::vector<std::string>{"a"});
  CHECK(std::set<std::string>(jobs.left.begin(), jobs.left.end()) == std::set<std::string>{"job:a", "job:b", "eval:a"});
}

TEST_CASE("runner pool: cancel drops queued work and stops running work, telling which", "[runner_pool]") {
  RunnerPool pool;
  Recorder r;
  RunnerPool::Lane lane = pool.add_lane("job", 1, 0, r.run(), r.listeners());
  pool.queue("job", "running");
  REQUIRE(test::eventually([&] { return r.running == 1; }));
  pool.queue("job", "queued");
  CHECK(pool.cancel("job", "queued") == Cancelled::waiting);
  CHECK(pool.cancel("job", "running") == Cancelled::stopped);
  CHECK(pool.cancel("job", "never") == Cancelled::not_held);
  CHECK(pool.cancel("eval", "running") == Cancelled::not_held);
  REQUIRE(test::eventually([&] { return r.count_left() == 1; }));  // the stopped run; the dropped one is its service's to tell
  CHECK(r.ran == std::vector<std::string>{"running"});
}

TEST_CASE("runner pool: a run that asks to retry is paused with its reason, then runs again", "[runner_pool]") {
  RunnerPool pool;
  std::atomic<int> runs{0};
  std::atomic<int> paused{0};
  RunnerPool::Lane lane = pool.add_lane(
      "job", 1, 0.05,
      [&](const std::string&, const RunControl&) -> std::optional<std::string> {
        return ++runs == 1 ? std::optional<std::string>("disk full") : std::nullopt;
      },
      {[&](const std::string&) { ++paused; }, {}});
  pool.queue("job", "a");
  REQUIRE(test::eventually([&] { return paused == 1; }));
  const auto why = pool.paused("job", "a");
  // Either still paused with its reason, or already retried after the 50 ms.
  CHECK((why == std::optional<std::string>("disk full") || runs == 2));
  REQUIRE(test::eventually([&] { return runs == 2 && !pool.paused("job", "a"); }));
}

TEST_CASE("runner pool: paused work can be cancelled, and a removed lane stops its runs as a shutdown does",
          "[runner_pool]") {
  RunnerPool pool;
  Recorder r;
  {
    RunnerPool::Lane retrying = pool.add_lane(
        "eval", 1, 3600, [](const std::string&, const RunControl&) { return std::optional<std::string>("full"); });
    pool.queue("eval", "p");
    REQUIRE(test::eventually([&] { return pool.paused("eval", "p").has_value(); }));
    CHECK(pool.cancel("eval", "p") == Cancelled::waiting);
    CHECK_FALSE(pool.paused("eval", "p"));
  }
  {
    RunnerPool::Lane lane = pool.add_lane("job", 1, 0, r.run(), r.listeners());
    pool.queue("job", "a");
    REQUIRE(test::eventually([&] { return r.running == 1; }));
  }  // the lane goes: its run is stopped and the work is not said to have left
  CHECK(r.running == 0);
  CHECK(r.count_left() == 0);
}
