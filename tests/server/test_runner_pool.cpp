#include <catch2/catch.hpp>

#include <atomic>
#include <condition_variable>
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
  std::condition_variable released;
  bool release = false;  // under mutex
  std::atomic<int> running{0};
  std::atomic<bool> overstayed{false};

  /// Lets every run, held or to come, end.
  void let_go() {
    std::lock_guard<std::mutex> lock(mutex);
    release = true;
    released.notify_all();
  }

  WorkRun run() {
    return [this](const std::string& id, const RunControl& control) -> std::optional<std::string> {
      std::unique_lock<std::mutex> lock(mutex);
      ran.push_back(id);
      ++running;
      // Woken by let_go(); the pool's stop is a flag with no notification (real runs poll it
      // between rollouts too), so the wait looks at it every millisecond. A run held past the
      // deadline is the failure, not a hang.
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (!release && !control.stop)
        if (released.wait_until(lock, std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(1))) ==
                std::cv_status::timeout &&
            std::chrono::steady_clock::now() >= deadline) {
          overstayed = true;
          break;
        }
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
  jobs.let_go();
  evals.let_go();
  REQUIRE(test::eventually([&] { return jobs.count_left() == 3 && evals.count_left() == 3; }));
  CHECK(jobs.ran == std::vector<std::string>{"a", "b"});
  CHECK(evals.ran == std::vector<std::string>{"a"});
  CHECK_FALSE(jobs.overstayed);
  CHECK_FALSE(evals.overstayed);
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
  CHECK_FALSE(r.overstayed);  // the cancel stopped it, not the deadline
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
