#include "server/execution/thread_pool.h"

#include <algorithm>
#include <exception>

namespace locomod {

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void ThreadPool::submit(const void* owner, std::function<void()> fn) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back({owner, std::move(fn)});
  }
  wake_.notify_one();
}

size_t ThreadPool::withdraw(const void* owner) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto mine = [owner](const Queued& t) { return t.owner == owner; };
  const size_t n = std::count_if(queue_.begin(), queue_.end(), mine);
  queue_.erase(std::remove_if(queue_.begin(), queue_.end(), mine), queue_.end());
  return n;
}

void ThreadPool::run_all(const std::vector<std::function<void()>>& fns) {
  std::mutex done_mutex;
  std::condition_variable done;
  size_t remaining = fns.size();
  std::exception_ptr first_error;
  for (const std::function<void()>& fn : fns)
    submit(&done, [&, f = &fn] {
      std::exception_ptr error;
      try {
        (*f)();
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(done_mutex);
      if (error && !first_error) first_error = error;
      if (--remaining == 0) done.notify_one();
    });
  std::unique_lock<std::mutex> lock(done_mutex);
  done.wait(lock, [&] { return remaining == 0; });
  if (first_error) std::rethrow_exception(first_error);
}

void ThreadPool::work() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      task = std::move(queue_.front().fn);
      queue_.pop_front();
    }
    task();
  }
}

}  // namespace locomod
