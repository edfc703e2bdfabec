// The operator of `locomod sim-robot`: switches the modules the scene's waypoints name by
// command, as a rollout's path does, sends the session's timed commands, and takes the scene's
// fallback path when the runtime reports a module out.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/deploy/sim_link.h"
#include "sim/waypoints.h"

namespace locomod::deploy {

/// An operator's command at a simulated time ("disable obstacle" at 5 s).
struct TimedCommand {
  double time_s = 0;
  std::string command;
};

/// Parses "5:disable obstacle" (SECONDS:COMMAND). Throws std::invalid_argument.
TimedCommand parse_timed_command(const std::string& text);

/// Speaks to the runtime over a SimLink. A command sent before the runtime subscribed is lost,
/// so what the path wants of each module is said again while the runtime's status disagrees.
class SimOperator {
 public:
  SimOperator(SimLink& link, std::vector<TimedCommand> commands);
  /// What the path calls to switch a module (at the time last given to at()).
  const sim::ModuleSwitch& switcher() const { return switch_; }
  /// The simulated time the switches happen at.
  void at(double t) { now_t_ = t; }
  /// Whether `status` shows the path's switches (modules it lacks do not count); says again
  /// what it does not show, once per repeat period of time t.
  bool reconciled(const nlohmann::json& status, double t);
  /// Times restart (the wait for the runtime ran on wall time, the walk runs on simulated time).
  void restart_repeats();
  /// Sends the timed commands due by `t`; each is logged and kept in `events`.
  void send_due(double t, std::vector<std::string>& events, const std::function<void(const std::string&)>& log);
  /// The modules `status` reports off for the first time whose fallback path `path` takes, in order.
  std::vector<std::string> take_fallbacks(const nlohmann::json& status, sim::WaypointTracker& path);

 private:
  void say(const std::string& module, double activation, double t);

  SimLink& link_;
  std::vector<TimedCommand> commands_;  // by time
  size_t next_command_ = 0;
  std::map<std::string, double> wanted_, said_at_;
  std::set<std::string> out_;  // modules the runtime reports off
  double now_t_ = 0;
  sim::ModuleSwitch switch_;
};

}  // namespace locomod::deploy
