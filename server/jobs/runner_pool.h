// The job server's one scheduler: training jobs, evaluations and campaign steps are kinds of work
// on one queue, with one way to cancel, to pause on a full disk and try again, and to tell that
// a piece of work left the pool (as gz-common's WorkerPool or Ray's scheduler serve every task).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace locomod {

/// What a run reads to know it should end early: `stop` for any reason, `cancelled` when the
/// reason is a cancel rather than a shutdown (a shutdown leaves the work to resume next start).
struct RunControl {
  std::atomic<bool> stop{false};
  std::atomic<bool> cancelled{false};
};

/// Runs one piece of work of a kind to its end, or until `control.stop`. Returns nothing when the
/// pool is done with it, or why it must be tried again later (no room to store its progress).
using WorkRun = std::function<std::optional<std::string>(const std::string& id, const RunControl& control)>;

/// What a lane is told besides running its work. Each runs in the thread that made the change,
/// with no lock of the pool held, and must not block.
struct LaneListeners {
  /// The lane's own work `id` was paused: RunnerPool::paused() has its reason now.
  std::function<void(const std::string& id)> paused;
  /// Work of any kind left the pool: its run returned for good (not for a shutdown), or its
  /// service marked it cancelled while it waited (RunnerPool::left).
  std::function<void(const std::string& kind, const std::string& id)> left;
};

/// What RunnerPool::cancel found.
enum class Cancelled {
  not_held,  // neither queued, paused nor running: the caller decides whether it exists
  waiting,   // it was queued or paused (or paused on its way out) and is dropped: the caller marks it
  stopped,   // its run ended, told it was cancelled: the run marked it itself
};

/// A queue shared by kinds of work, each served by its own runner threads (a lane). Work is
/// named by its kind and id; a runner takes the oldest queued work of its kind. A run that asks
/// to be tried again is paused, then queued again after its lane's retry delay.
class RunnerPool {
 public:
  /// A kind's runners; the kind leaves the pool (its runs stopped as by a shutdown, its queued
  /// and paused work dropped) when the lane is destroyed.
  class Lane {
   public:
    ~Lane();
    Lane(Lane&& other) noexcept : pool_(std::exchange(other.pool_, nullptr)), kind_(std::move(other.kind_)) {}
    Lane(const Lane&) = delete;
    Lane& operator=(const Lane&) = delete;
    Lane& operator=(Lane&&) = delete;

   private:
    friend class RunnerPool;  // add_lane() makes lanes
    Lane(RunnerPool& pool, std::string kind) : pool_(&pool), kind_(std::move(kind)) {}

    RunnerPool* pool_;
    std::string kind_;
  };

  RunnerPool() = default;
  /// Every lane must be gone first: their runs call back into their services.
  ~RunnerPool() = default;
  RunnerPool(const RunnerPool&) = delete;
  RunnerPool& operator=(const RunnerPool&) = delete;

  /// Starts `runners` threads (at least one) that run the work of `kind`; work paused by its run
  /// is queued again `retry_s` seconds later.
  Lane add_lane(const std::string& kind, int runners, double retry_s, WorkRun run, LaneListeners listeners = {});
  /// Queues the work, unless it is queued already.
  void queue(const std::string& kind, const std::string& id);
  /// Drops queued or paused work, or stops a running one and waits for its run to return.
  Cancelled cancel(const std::string& kind, const std::string& id);
  /// Why the work is paused, while it waits to be tried again.
  std::optional<std::string> paused(const std::string& kind, const std::string& id);
  /// Tells every lane that the work left: for a service that marked work cancel() dropped.
  void left(const std::string& kind, const std::string& id);

 private:
  using Key = std::pair<std::string, std::string>;  // kind, id
  using Clock = std::chrono::steady_clock;
  struct Paused {
    std::string reason;
    Clock::time_point retry;
  };
  struct LaneState {
    WorkRun run;
    double retry_s = 0;
    LaneListeners listeners;
    bool stopping = false;
    std::vector<std::thread> runners;
  };

  void runner(const std::string& kind);
  /// The oldest queued work of `kind` once there is one, or nothing when the lane stops. Call
  /// with mutex_ held.
  std::optional<Key> next(const std::string& kind, std::unique_lock<std::mutex>& lock);
  /// Queues the paused work whose retry is due; returns when the next one is. Call with mutex_ held.
  std::optional<Clock::time_point> requeue_due();
  void remove_lane(const std::string& kind);
  /// Takes the work out of the queue and the paused; whether it was in either. Call with mutex_ held.
  bool drop_waiting(const Key& key);
  /// Calls `tell` with each lane's listeners; a lane is not removed while they run.
  void tell_lanes(const std::function<void(const LaneListeners&)>& tell);

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::deque<Key> queue_;
  std::map<Key, std::shared_ptr<RunControl>> active_;
  std::map<Key, Paused> paused_;
  std::map<std::string, LaneState> lanes_;
  int telling_ = 0;  // listeners running now

};

}  // namespace locomod
