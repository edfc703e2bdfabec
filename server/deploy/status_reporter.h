// The runtime's status, formatted and sent off the control loop: building a JSON document
// allocates and a bridge's send may block, neither of which a real-time loop may do.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace locomod::deploy {

/// One module as the status reports it.
struct ModuleStatus {
  std::string name;
  bool present = true;
  bool enabled = true;
  double activation = 1.0;
  std::string off_because;
};

/// The runtime's state at one step: what status_json() sends on the status topic.
struct RuntimeStatus {
  std::string state;
  double time_s = 0;
  int64_t steps = 0, deadline_misses = 0, holds = 0;
  std::string hold_reason, waiting_for;  // empty when not holding or waiting
  std::optional<double> heading_error_deg;
  std::string heading_source;
  std::vector<ModuleStatus> modules;
};

/// The status as one JSON document.
std::string status_json(const RuntimeStatus& s);

/// Sends statuses from a thread of its own at normal priority. The loop offers a copy of its
/// status and never waits: when the thread is busy taking the last one, offer() says so and
/// the loop offers again at its next step.
class StatusReporter {
 public:
  using Send = std::function<void(const std::string& json)>;
  explicit StatusReporter(Send send);
  /// Sends the last status offered, if not sent yet, then stops the thread.
  ~StatusReporter();
  StatusReporter(const StatusReporter&) = delete;
  StatusReporter& operator=(const StatusReporter&) = delete;

  /// Copies `s` for the thread to send (into storage kept from the last copies: no allocation
  /// once the strings have been as long before). False when the thread held it just then.
  bool offer(const RuntimeStatus& s);
  /// Blocks until every status offered has been sent (tests, the end of a run).
  void flush();

 private:
  void serve();

  Send send_;
  std::mutex mutex_;
  std::condition_variable wake_, sent_;
  RuntimeStatus offered_;
  bool pending_ = false, stopping_ = false;
  std::thread thread_;
};

}  // namespace locomod::deploy
