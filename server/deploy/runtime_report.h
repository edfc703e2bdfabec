// What `locomod run` tells a person: events stamped with controller and wall time, the
// terminal's status line, and the end-of-run summary (text and JSON), all from the status.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "server/deploy/status_reporter.h"
#include "server/deploy/timing_stats.h"

namespace locomod::deploy {

/// The timing of a paced run: how late each step woke and how long it computed.
struct LoopTiming {
  TimingStats lateness, compute;
  int64_t misses = 0;
  double rate_hz = 0;  // steps per wall second over the last second
};

/// The run's events (module changes, holds, pauses): each logged as it happens and kept for the
/// summary. Controller time stands still in a hold or a pause, so each also carries wall time.
class EventLog {
 public:
  using Log = std::function<void(const std::string&)>;
  explicit EventLog(Log log) : log_(std::move(log)) {}
  /// "at 12.50 s (2026-12-23 18:43:27.120): what".
  void note(double controller_time_s, const std::string& what);
  /// A line that is logged but not an event of the summary.
  void say(const std::string& line) const { log_(line); }
  const std::vector<std::string>& events() const { return events_; }

 private:
  Log log_;
  std::vector<std::string> events_;
};

/// "t 12.5 s | 60.0 Hz | running | misses 0 | modules obstacle (off: posture) | heading error 3 deg".
std::string status_line(const RuntimeStatus& s, double rate_hz);
/// Steps, misses, holds, the lateness and compute percentiles, then the events.
std::string run_summary(const RuntimeStatus& s, const LoopTiming& t, double rate_hz,
                        const std::vector<std::string>& events);
/// The status as JSON plus the rate, controller steps, timing percentiles and the events.
std::string run_summary_json(const RuntimeStatus& s, const LoopTiming& t, double rate_hz, int64_t controller_steps,
                             const std::vector<std::string>& events);

}  // namespace locomod::deploy
