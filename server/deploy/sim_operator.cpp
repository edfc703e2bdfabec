#include "server/deploy/sim_operator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "server/deploy/sensor_faults.h"

namespace locomod::deploy {
namespace {

// How long the operator waits for a switch to show in the runtime's status before saying it again.
constexpr double kRepeatAfter_s = 0.25;

std::string at_text(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "at %.2f s: ", t);
  return text;
}

}  // namespace

TimedCommand parse_timed_command(const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos || colon + 1 >= text.size())
    throw std::invalid_argument("command '" + text + "': expected SECONDS:COMMAND, e.g. '5:disable obstacle'");
  return {seconds_of(text.substr(0, colon), "command '" + text + "'"), text.substr(colon + 1)};
}

SimOperator::SimOperator(SimLink& link, std::vector<TimedCommand> commands) : link_(link), commands_(std::move(commands)) {
  std::stable_sort(commands_.begin(), commands_.end(),
                   [](const TimedCommand& a, const TimedCommand& b) { return a.time_s < b.time_s; });
  switch_ = [this](const std::string& module, double activation) {
    wanted_[module] = activation;
    say(module, activation, now_t_);
  };
}

void SimOperator::say(const std::string& module, double activation, double t) {
  link_.send_command((activation > 0.5 ? "activate " : "deactivate ") + module);
  said_at_[module] = t;
}

bool SimOperator::reconciled(const nlohmann::json& status, double t) {
  if (wanted_.empty()) return true;  // the path switches nothing: nothing to set
  if (!status.is_object() || !status.contains("modules") || !status["modules"].is_array()) return false;
  bool agree = true;
  for (const nlohmann::json& m : status["modules"]) {
    const auto w = wanted_.find(m.value("name", ""));
    if (w == wanted_.end() || std::abs(m.value("activation", w->second) - w->second) <= 1e-9) continue;
    agree = false;
    if (t - said_at_[w->first] >= kRepeatAfter_s) say(w->first, w->second, t);
  }
  return agree;
}

void SimOperator::restart_repeats() {
  for (auto& [module, t] : said_at_) t = 0;
}

void SimOperator::send_due(double t, std::vector<std::string>& events,
                           const std::function<void(const std::string&)>& log) {
  while (next_command_ < commands_.size() && commands_[next_command_].time_s <= t + 1e-9) {
    const std::string& c = commands_[next_command_++].command;
    log(at_text(t) + "operator: " + c);
    events.push_back(at_text(t) + "sent '" + c + "'");
    link_.send_command(c);
  }
}

std::vector<std::string> SimOperator::take_fallbacks(const nlohmann::json& status, sim::WaypointTracker& path) {
  std::vector<std::string> taken;
  if (!status.is_object() || !status.contains("modules") || !status["modules"].is_array()) return taken;
  for (const nlohmann::json& m : status["modules"]) {
    const std::string name = m.value("name", "");
    if (m.value("present", true) && m.value("enabled", true)) continue;
    if (!out_.insert(name).second) continue;
    if (path.on_module_removed(name)) taken.push_back(name);
  }
  return taken;
}

}  // namespace locomod::deploy
