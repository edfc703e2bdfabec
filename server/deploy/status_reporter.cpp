#include "server/deploy/status_reporter.h"

#include <pthread.h>
#include <sched.h>

#include <nlohmann/json.hpp>

namespace locomod::deploy {

std::string status_json(const RuntimeStatus& s) {
  nlohmann::json j;
  j["state"] = s.state;
  j["time_s"] = s.time_s;
  j["steps"] = s.steps;
  j["deadline_misses"] = s.deadline_misses;
  j["holds"] = s.holds;
  if (!s.hold_reason.empty()) j["hold_reason"] = s.hold_reason;
  if (!s.waiting_for.empty()) j["waiting_for"] = s.waiting_for;
  j["heading_error_deg"] = s.heading_error_deg ? nlohmann::json(*s.heading_error_deg) : nlohmann::json(nullptr);
  j["heading_source"] = s.heading_source;
  nlohmann::json modules = nlohmann::json::array();
  for (const ModuleStatus& m : s.modules)
    modules.push_back({{"name", m.name},
                       {"present", m.present},
                       {"enabled", m.enabled},
                       {"activation", m.activation},
                       {"off_because", m.off_because}});
  j["modules"] = modules;
  return j.dump();
}

StatusReporter::StatusReporter(Send send) : send_(std::move(send)), thread_([this] { serve(); }) {}

StatusReporter::~StatusReporter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool StatusReporter::offer(const RuntimeStatus& s) {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return false;
  offered_ = s;
  pending_ = true;
  lock.unlock();
  wake_.notify_one();
  return true;
}

void StatusReporter::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  sent_.wait(lock, [this] { return !pending_; });
}

void StatusReporter::serve() {
  // Formatting and sending may take their time: never at the loop's real-time priority.
  sched_param normal{};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
  RuntimeStatus taken;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return pending_ || stopping_; });
    if (!pending_) return;  // stopping, everything sent
    taken = offered_;
    lock.unlock();
    send_(status_json(taken));
    lock.lock();
    // Only now: flush() waits for the send, and a status offered meanwhile stays pending.
    if (offered_.steps == taken.steps && offered_.state == taken.state) pending_ = false;
    sent_.notify_all();
  }
}

}  // namespace locomod::deploy
