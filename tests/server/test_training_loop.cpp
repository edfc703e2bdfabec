#include <catch2/catch.hpp>

#include "server/training/training_loop.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

TrainingJob tiny_job() {
  return parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 6, "rollouts": 3})"), "test",
                   *test::plugins(), {});
}

/// Counts iterations; raises the cancel flag after `cancel_after` of them.
struct Counter : TrainingObserver {
  Counter(std::atomic<bool>& flag, int cancel_after) : flag(flag), cancel_after(cancel_after) {}
  void iteration_done(const TrainingRun&, const IterationRecord&) override {
    if (++done == cancel_after) flag = true;
  }
  std::atomic<bool>& flag;
  int cancel_after;
  int done = 0;
};

/// Raises the flag in the middle of its second run() and returns only part of the outcomes.
struct AbandoningExecutor : test::FakeExecutor {
  explicit AbandoningExecutor(std::atomic<bool>& flag) : flag(flag) {}
  std::vector<RolloutOutcome> run(const std::string& id, const RolloutJob& job, const std::vector<RolloutTask>& tasks,
                                  const std::atomic<bool>* abandon) override {
    if (++calls == 2) flag = true;
    return FakeExecutor::run(id, job, tasks, abandon);
  }
  std::atomic<bool>& flag;
  int calls = 0;
};

}  // namespace

TEST_CASE("training loop: runs to the end, or stops between iterations on cancel", "[training_loop]") {
  std::atomic<bool> cancel{false};
  test::FakeExecutor executor;
  TrainingRun full("full", tiny_job());
  Counter all(cancel, -1);
  CHECK(run_training(full, executor, all, &cancel));
  CHECK(all.done == 6);

  TrainingRun part("part", tiny_job());
  Counter two(cancel, 2);
  CHECK_FALSE(run_training(part, executor, two, &cancel));
  CHECK(part.iteration() == 2);
}

TEST_CASE("training loop: an iteration abandoned by the executor is not told to the learner", "[training_loop]") {
  std::atomic<bool> cancel{false};
  AbandoningExecutor executor(cancel);
  TrainingRun run("abandoned", tiny_job());
  Counter counter(cancel, -1);
  CHECK_FALSE(run_training(run, executor, counter, &cancel));
  CHECK(run.iteration() == 1);  // the second iteration came back partial and was dropped
  CHECK(counter.done == 1);
}
