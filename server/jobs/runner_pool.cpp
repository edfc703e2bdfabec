#include "server/jobs/runner_pool.h"

#include <algorithm>

namespace locomod {

RunnerPool::Lane::~Lane() {
  if (pool_) pool_->remove_lane(kind_);
}

RunnerPool::Lane RunnerPool::add_lane(const std::string& kind, int runners, double retry_s, WorkRun run,
                                     LaneListeners listeners) {
  std::lock_guard<std::mutex> lock(mutex_);
  LaneState& lane = lanes_[kind];
  lane.run = std::move(run);
  lane.retry_s = retry_s;
  lane.listeners = std::move(listeners);
  for (int i = 0; i < std::max(1, runners); ++i) lane.runners.emplace_back([this, kind] { runner(kind); });
  return Lane(*this, kind);
}

void RunnerPool::remove_lane(const std::string& kind) {
  std::vector<std::thread> runners;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    LaneState& lane = lanes_.at(kind);
    lane.stopping = true;
    for (auto& [key, control] : active_)
      if (key.first == kind) control->stop = true;
    queue_.erase(std::remove_if(queue_.begin(), queue_.end(), [&](const Key& k) { return k.first == kind; }),
                 queue_.end());
    for (auto it = paused_.begin(); it != paused_.end();) it = it->first.first == kind ? paused_.erase(it) : ++it;
    runners = std::move(lane.runners);
  }
  wake_.notify_all();
  for (std::thread& t : runners) t.join();
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return telling_ == 0; });  // its listeners may be running elsewhere
  lanes_.erase(kind);
}

void RunnerPool::queue(const std::string& kind, const std::string& id) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const Key key{kind, id};
    if (std::find(queue_.begin(), queue_.end(), key) != queue_.end()) return;
    queue_.push_back(key);
  }
  wake_.notify_all();  // the runners of every lane wait on the one condition
}

bool RunnerPool::drop_waiting(const Key& key) {
  const auto queued = std::find(queue_.begin(), queue_.end(), key);
  const bool was_queued = queued != queue_.end();
  if (was_queued) queue_.erase(queued);
  return paused_.erase(key) > 0 || was_queued;
}

Cancelled RunnerPool::cancel(const std::string& kind, const std::string& id) {
  const Key key{kind, id};
  std::unique_lock<std::mutex> lock(mutex_);
  bool waiting = drop_waiting(key), ran = false;
  // Again while it runs: a run that paused on its way out may be queued and taken again at once.
  for (auto it = active_.find(key); it != active_.end(); it = active_.find(key)) {
    const std::shared_ptr<RunControl> control = it->second;
    control->cancelled = true;
    control->stop = true;
    finished_.wait(lock, [&] {
      const auto now = active_.find(key);
      return now == active_.end() || now->second != control;
    });
    waiting = drop_waiting(key);  // paused on its way out: the cancel is not marked yet
    ran = true;
  }
  if (waiting) return Cancelled::waiting;
  return ran ? Cancelled::stopped : Cancelled::not_held;
}

std::optional<std::string> RunnerPool::paused(const std::string& kind, const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = paused_.find({kind, id});
  if (it == paused_.end()) return std::nullopt;
  return it->second.reason;
}

void RunnerPool::left(const std::string& kind, const std::string& id) {
  tell_lanes([&](const LaneListeners& l) {
    if (l.left) l.left(kind, id);
  });
}

void RunnerPool::tell_lanes(const std::function<void(const LaneListeners&)>& tell) {
  std::vector<LaneListeners> listeners;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [kind, lane] : lanes_)
      if (!lane.stopping) listeners.push_back(lane.listeners);
    ++telling_;
  }
  for (const LaneListeners& l : listeners) tell(l);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    --telling_;
  }
  finished_.notify_all();
}

std::optional<RunnerPool::Clock::time_point> RunnerPool::requeue_due() {
  std::optional<Clock::time_point> next;
  const auto now = Clock::now();
  bool moved = false;
  for (auto it = paused_.begin(); it != paused_.end();) {
    // Only once no runner has it: work pauses from inside its run.
    if (it->second.retry <= now && !active_.count(it->first)) {
      queue_.push_back(it->first);
      it = paused_.erase(it);
      moved = true;
      continue;
    }
    if (!next || it->second.retry < *next) next = it->second.retry;
    ++it;
  }
  if (moved) wake_.notify_all();  // the work may be another lane's
  return next;
}

std::optional<RunnerPool::Key> RunnerPool::next(const std::string& kind, std::unique_lock<std::mutex>& lock) {
  for (;;) {
    const auto next_retry = requeue_due();
    if (lanes_.at(kind).stopping) return std::nullopt;
    const auto it = std::find_if(queue_.begin(), queue_.end(), [&](const Key& k) { return k.first == kind; });
    if (it != queue_.end()) {
      const Key key = *it;
      queue_.erase(it);
      return key;
    }
    if (next_retry) wake_.wait_until(lock, *next_retry);
    else wake_.wait(lock);
  }
}

void RunnerPool::runner(const std::string& kind) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    const std::optional<Key> key = next(kind, lock);
    if (!key) return;
    const auto control = std::make_shared<RunControl>();
    active_[*key] = control;
    const WorkRun& run = lanes_.at(kind).run;
    lock.unlock();
    const std::optional<std::string> retry = run(key->second, *control);
    lock.lock();
    active_.erase(*key);
    const LaneState& lane = lanes_.at(kind);
    const bool pause = retry && !lane.stopping;
    if (pause) {
      const auto delay = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(lane.retry_s));
      paused_[*key] = {*retry, Clock::now() + delay};
    }
    const bool over = !retry && !(control->stop && !control->cancelled);  // not a shutdown's stop
    const std::function<void(const std::string&)> tell_paused = lane.listeners.paused;
    finished_.notify_all();
    if (!over && !pause) continue;
    lock.unlock();
    if (pause && tell_paused) tell_paused(key->second);
    if (over) left(kind, key->second);
    lock.lock();
  }
}

}  // namespace locomod
