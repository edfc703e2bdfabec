// Fan-out of server events (job changes, committed iterations) to the clients of GET /events.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace locomod {

/// One published event: its sequence number, its type ("job", "iteration", ...) and its data
/// as one line of JSON text.
struct ServerEvent {
  uint64_t id = 0;
  std::string type;
  std::string data;
};

/// Hands every published event to every subscriber through a bounded queue of its own.
/// publish() never waits for a subscriber: one that falls `queue_limit` events behind is
/// dropped (its stream ends, and its client reloads and subscribes again), so a slow client
/// costs the training threads that publish nothing but a copy of a shared pointer.
class EventHub {
 public:
  class Subscription;
  static constexpr size_t kDefaultQueueLimit = 1024;

  explicit EventHub(size_t queue_limit = kDefaultQueueLimit);
  /// Closes every subscription; they may outlive the hub.
  ~EventHub();
  EventHub(const EventHub&) = delete;
  EventHub& operator=(const EventHub&) = delete;

  /// Queues the event for every current subscriber. Thread-safe; strings that are not UTF-8
  /// are replaced rather than thrown on.
  void publish(const std::string& type, const nlohmann::json& data);
  /// A subscription to the events published from now on, or an already closed one after close().
  std::shared_ptr<Subscription> subscribe();
  /// Ends every subscription (their waits return at once) and refuses new ones: for shutdown,
  /// so that open event streams do not hold up a server that stops.
  void close();
  size_t subscribers() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

/// One subscriber's queue; unsubscribes when destroyed.
class EventHub::Subscription {
 public:
  enum class Wait { event, timeout, closed };
  ~Subscription();
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

  /// Takes the oldest queued event into `out`, waiting up to `timeout` for one. `closed` once
  /// the hub closed or dropped this subscriber; no event follows then.
  Wait next(ServerEvent& out, std::chrono::milliseconds timeout);
  /// Whether the hub dropped this subscriber for falling behind (rather than closing).
  bool dropped() const;

 private:
  friend class EventHub;
  struct Queue;
  Subscription(std::shared_ptr<State> hub, std::shared_ptr<Queue> queue);
  std::shared_ptr<State> hub_;
  std::shared_ptr<Queue> queue_;
};

}  // namespace locomod
