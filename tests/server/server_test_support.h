// Test doubles and helpers shared by the job server's tests: a deterministic executor without
// physics, tiny jobs, temporary folders, and child processes of the locomod executable.
#pragma once

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/plugin_registry.h"
#include "server/execution/executor.h"

namespace locomod::test {

/// The shipped plugins, loaded once per test process.
inline std::shared_ptr<const PluginRegistry> plugins() {
  static auto registry = std::make_shared<const PluginRegistry>(PluginRegistry::load_default());
  return registry;
}

/// A made-up reward with its optimum at all weights 0.3: the learner improves, deterministically.
inline RolloutOutcome fake_outcome(const RolloutTask& t) {
  RolloutOutcome o;
  o.iteration = t.iteration;
  o.k = t.k;
  double cost = 0;
  for (double w : t.weights) cost += (w - 0.3) * (w - 0.3);
  o.reward.total = -cost;
  o.reward.terms = {{"cost", cost}, {"seed_bit", double(t.seed & 1)}};
  return o;
}

/// Runs tasks in the calling thread with fake_outcome, optionally sleeping per task; honours
/// abandon between tasks like a real executor.
class FakeExecutor : public Executor {
 public:
  explicit FakeExecutor(std::chrono::milliseconds per_task = std::chrono::milliseconds(0)) : per_task_(per_task) {}
  std::vector<RolloutOutcome> run(const std::string&, const RolloutJob&, const std::vector<RolloutTask>& tasks,
                                  const std::atomic<bool>* abandon) override {
    std::vector<RolloutOutcome> out;
    for (const RolloutTask& t : tasks) {
      if (abandon && abandon->load()) break;
      if (per_task_.count()) std::this_thread::sleep_for(per_task_);
      out.push_back(fake_outcome(t));
      std::lock_guard<std::mutex> lock(mutex_);
      ran_.push_back(t.job_id);
    }
    return out;
  }
  void forget(const std::string&) override {}
  int workers() const override { return 1; }
  /// Job ids of the tasks run so far, in order.
  std::vector<std::string> ran() {
    std::lock_guard<std::mutex> lock(mutex_);
    return ran_;
  }

 private:
  std::chrono::milliseconds per_task_;
  std::mutex mutex_;
  std::vector<std::string> ran_;
};

/// A fresh empty folder under the build tree, removed when the test ends.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static std::atomic<int> n{0};
    path_ = std::string(LOCOMOD_TEST_BINARY_DIR) + "/tmp-server/" + tag + "-" + std::to_string(::getpid()) + "-" +
            std::to_string(n++);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Polls `done` every 10 ms until it holds or `timeout` passes; returns whether it held.
template <typename F>
bool eventually(F done, std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace locomod::test
