// The default executor: a fixed set of worker threads in this process.
#pragma once

#include <map>
#include <memory>
#include <mutex>

#include "server/execution/executor.h"
#include "server/execution/thread_pool.h"

namespace locomod {

/// Worker threads (one per core by default) that take rollout tasks first come, first served,
/// so concurrent jobs share them. Each job's RolloutContext is built once and cached.
class LocalPool : public Executor {
 public:
  /// threads <= 0 means one per core.
  LocalPool(std::shared_ptr<const PluginRegistry> plugins, int threads = 0);

  std::vector<RolloutOutcome> run(const std::string& job_id, const RolloutJob& job,
                                  const std::vector<RolloutTask>& tasks,
                                  const std::atomic<bool>* abandon) override;
  void forget(const std::string& job_id) override;
  int workers() const override { return pool_.threads(); }

 private:
  std::shared_ptr<const RolloutContext> context(const std::string& job_id, const RolloutJob& job);

  std::shared_ptr<const PluginRegistry> plugins_;
  std::mutex mutex_;  // guards contexts_
  std::map<std::string, std::shared_ptr<const RolloutContext>> contexts_;
  ThreadPool pool_;   // last member: its threads stop before the contexts go
};

}  // namespace locomod
