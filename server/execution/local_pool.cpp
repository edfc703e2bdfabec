#include "server/execution/local_pool.h"

#include <chrono>
#include <condition_variable>

namespace locomod {

LocalPool::LocalPool(std::shared_ptr<const PluginRegistry> plugins, int threads)
    : plugins_(std::move(plugins)), pool_(threads) {}

std::shared_ptr<const RolloutContext> LocalPool::context(const std::string& job_id, const RolloutJob& job) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = contexts_.find(job_id);
  if (it == contexts_.end()) it = contexts_.emplace(job_id, job.context(plugins_)).first;
  return it->second;
}

void LocalPool::forget(const std::string& job_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  contexts_.erase(job_id);
}

std::vector<RolloutOutcome> LocalPool::run(const std::string& job_id, const RolloutJob& job,
                                           const std::vector<RolloutTask>& tasks, const std::atomic<bool>* abandon) {
  const std::shared_ptr<const RolloutContext> ctx = context(job_id, job);
  std::vector<RolloutOutcome> out(tasks.size());
  std::vector<bool> ran(tasks.size(), false);
  std::mutex done_mutex;
  std::condition_variable done;
  size_t remaining = tasks.size();
  const void* const owner = &out;  // so that an abandoned call withdraws only its own tasks
  for (size_t i = 0; i < tasks.size(); ++i)
    pool_.submit(owner, [&, i] {
      RolloutOutcome o = ctx->run(tasks[i]);
      std::lock_guard<std::mutex> l(done_mutex);
      out[i] = std::move(o);
      ran[i] = true;
      if (--remaining == 0) done.notify_one();
    });
  std::unique_lock<std::mutex> lock(done_mutex);
  // The flag is read before every wait, so a run abandoned from the start returns at once.
  while (remaining != 0) {
    if (!abandon || !abandon->load()) {
      done.wait_for(lock, std::chrono::milliseconds(20));
      continue;
    }
    lock.unlock();
    const size_t withdrawn = pool_.withdraw(owner);
    lock.lock();
    remaining -= withdrawn;
    // The rollouts already running reference this frame: wait for them, then drop the rest.
    done.wait(lock, [&] { return remaining == 0; });
    std::vector<RolloutOutcome> finished;
    for (size_t i = 0; i < tasks.size(); ++i)
      if (ran[i]) finished.push_back(std::move(out[i]));
    return finished;
  }
  return out;
}

}  // namespace locomod
