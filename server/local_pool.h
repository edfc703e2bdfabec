// The default executor: a fixed set of worker threads in this process.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "server/executor.h"

namespace locomod {

/// Worker threads (one per core by default) that take rollout tasks first come, first served,
/// so concurrent jobs share them. Each job's RolloutContext is built once and cached.
class LocalPool : public Executor {
 public:
  /// threads <= 0 means one per core.
  LocalPool(std::shared_ptr<const PluginRegistry> plugins, int threads = 0);
  ~LocalPool() override;
  LocalPool(const LocalPool&) = delete;
  LocalPool& operator=(const LocalPool&) = delete;

  std::vector<RolloutOutcome> run(const std::string& job_id, const TrainingJob& job,
                                  const std::vector<RolloutTask>& tasks,
                                  const std::atomic<bool>* abandon) override;
  void forget(const std::string& job_id) override;
  int workers() const override { return static_cast<int>(threads_.size()); }

 private:
  std::shared_ptr<const RolloutContext> context(const std::string& job_id, const TrainingJob& job);
  void work();

  std::shared_ptr<const PluginRegistry> plugins_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  struct Queued {
    const void* owner;  // the run() call that queued it, so an abandoned call can withdraw it
    std::function<void()> fn;
  };
  std::deque<Queued> queue_;
  std::map<std::string, std::shared_ptr<const RolloutContext>> contexts_;
  bool stopping_ = false;
};

}  // namespace locomod
