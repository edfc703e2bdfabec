#include "server/jobs/event_hub.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

namespace locomod {

struct EventHub::Subscription::Queue {
  std::condition_variable wake;
  // Shared: every subscriber queues the same event, serialized once.
  std::deque<std::shared_ptr<const ServerEvent>> events;
  bool closed = false;
  bool dropped = false;
};

// One mutex for the hub and all its queues: a publish touches every queue anyway, and holding
// it is only ever a push or a pop.
struct EventHub::State {
  explicit State(size_t limit) : limit(limit) {}
  mutable std::mutex mutex;
  const size_t limit;
  bool closed = false;
  uint64_t next_id = 1;
  std::vector<std::shared_ptr<Subscription::Queue>> queues;
};

EventHub::EventHub(size_t queue_limit) : state_(std::make_shared<State>(std::max<size_t>(1, queue_limit))) {}

EventHub::~EventHub() { close(); }

void EventHub::publish(const std::string& type, const nlohmann::json& data) {
  auto event = std::make_shared<ServerEvent>();
  event->type = type;
  event->data = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::lock_guard<std::mutex> lock(state_->mutex);
  if (state_->closed) return;
  event->id = state_->next_id++;
  for (auto it = state_->queues.begin(); it != state_->queues.end();) {
    Subscription::Queue& q = **it;
    if (q.events.size() >= state_->limit) {
      // Losing events silently would leave a client with a wrong curve: end its stream instead.
      q.events.clear();
      q.closed = q.dropped = true;
      q.wake.notify_all();
      it = state_->queues.erase(it);
      continue;
    }
    q.events.push_back(event);
    q.wake.notify_all();
    ++it;
  }
}

std::shared_ptr<EventHub::Subscription> EventHub::subscribe() {
  auto queue = std::make_shared<Subscription::Queue>();
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    if (state_->closed) queue->closed = true;
    else state_->queues.push_back(queue);
  }
  return std::shared_ptr<Subscription>(new Subscription(state_, std::move(queue)));
}

void EventHub::close() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->closed = true;
  for (auto& q : state_->queues) {
    q->closed = true;
    q->wake.notify_all();
  }
  state_->queues.clear();
}

size_t EventHub::subscribers() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->queues.size();
}

EventHub::Subscription::Subscription(std::shared_ptr<State> hub, std::shared_ptr<Queue> queue)
    : hub_(std::move(hub)), queue_(std::move(queue)) {}

EventHub::Subscription::~Subscription() {
  std::lock_guard<std::mutex> lock(hub_->mutex);
  auto& queues = hub_->queues;
  queues.erase(std::remove(queues.begin(), queues.end(), queue_), queues.end());
}

EventHub::Subscription::Wait EventHub::Subscription::next(ServerEvent& out, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(hub_->mutex);
  queue_->wake.wait_for(lock, timeout, [this] { return !queue_->events.empty() || queue_->closed; });
  if (!queue_->events.empty()) {
    out = *queue_->events.front();
    queue_->events.pop_front();
    return Wait::event;
  }
  return queue_->closed ? Wait::closed : Wait::timeout;
}

bool EventHub::Subscription::dropped() const {
  std::lock_guard<std::mutex> lock(hub_->mutex);
  return queue_->dropped;
}

}  // namespace locomod
