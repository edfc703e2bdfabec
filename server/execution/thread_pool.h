// A fixed set of worker threads taking tasks from one queue, first come, first served.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace locomod {

/// Worker threads (one per core by default) shared by every caller. Tasks carry an owner tag
/// so that a caller can withdraw the ones that have not started yet.
class ThreadPool {
 public:
  /// threads <= 0 means one per core.
  explicit ThreadPool(int threads = 0);
  /// Lets running tasks finish; tasks still queued are dropped.
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  void submit(const void* owner, std::function<void()> fn);
  /// Removes the queued tasks of `owner`; returns how many. Tasks already running go on.
  size_t withdraw(const void* owner);
  /// Runs every function on the pool and returns when all have; the first exception one of
  /// them threw is rethrown after all finished.
  void run_all(const std::vector<std::function<void()>>& fns);
  int threads() const { return static_cast<int>(threads_.size()); }

 private:
  void work();

  struct Queued {
    const void* owner;
    std::function<void()> fn;
  };
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Queued> queue_;
  bool stopping_ = false;
};

}  // namespace locomod
