#include "server/local_pool.h"

#include <algorithm>

namespace locomod {

LocalPool::LocalPool(std::shared_ptr<const PluginRegistry> plugins, int threads) : plugins_(std::move(plugins)) {
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
}

LocalPool::~LocalPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

std::shared_ptr<const RolloutContext> LocalPool::context(const std::string& job_id, const TrainingJob& job) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = contexts_.find(job_id);
  if (it == contexts_.end()) it = contexts_.emplace(job_id, std::make_shared<RolloutContext>(job, plugins_)).first;
  return it->second;
}

void LocalPool::forget(const std::string& job_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  contexts_.erase(job_id);
}

std::vector<RolloutOutcome> LocalPool::run(const std::string& job_id, const TrainingJob& job,
                                           const std::vector<RolloutTask>& tasks) {
  const std::shared_ptr<const RolloutContext> ctx = context(job_id, job);
  std::vector<RolloutOutcome> out(tasks.size());
  std::mutex done_mutex;
  std::condition_variable done;
  size_t remaining = tasks.size();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t i = 0; i < tasks.size(); ++i)
      queue_.emplace_back([&, i] {
        RolloutOutcome o = ctx->run(tasks[i]);
        std::lock_guard<std::mutex> l(done_mutex);
        out[i] = std::move(o);
        if (--remaining == 0) done.notify_one();
      });
  }
  wake_.notify_all();
  std::unique_lock<std::mutex> lock(done_mutex);
  done.wait(lock, [&] { return remaining == 0; });
  return out;
}

void LocalPool::work() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    task();
  }
}

}  // namespace locomod
