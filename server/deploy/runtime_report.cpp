#include "server/deploy/runtime_report.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include <nlohmann/json.hpp>

namespace locomod::deploy {
namespace {

/// The wall clock now, local time to the millisecond: a hold's or a pause's duration is read
/// between two events (controller time stands still meanwhile).
std::string wall_text() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const long ms = long(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm local{};
  localtime_r(&t, &local);
  char text[48];
  std::snprintf(text, sizeof text, "%04d-%02d-%02d %02d:%02d:%02d.%03ld", local.tm_year + 1900, local.tm_mon + 1,
                local.tm_mday, local.tm_hour, local.tm_min, local.tm_sec, ms);
  return text;
}

bool preparing(const RuntimeStatus& s) { return s.state == "waiting" || s.state == "ramping"; }

}  // namespace

void EventLog::note(double controller_time_s, const std::string& what) {
  char at[32];
  std::snprintf(at, sizeof at, "%.2f s", controller_time_s);
  const std::string line = "at " + std::string(at) + " (" + wall_text() + "): " + what;
  events_.push_back(line);
  log_(line);
}

std::string status_line(const RuntimeStatus& s, double rate_hz) {
  std::string on, off;
  for (const ModuleStatus& m : s.modules) {
    std::string& list = m.present && m.enabled ? on : off;
    list += (list.empty() ? "" : " ") + m.name;
  }
  const std::string heading =
      s.heading_error_deg ? std::to_string(std::lround(*s.heading_error_deg)) + " deg" : std::string("-");
  char text[256];
  std::snprintf(text, sizeof text, "t %7.1f s | %5.1f Hz | %-8s | misses %lld | modules %s%s%s | heading error %s",
                s.time_s, rate_hz, s.state.c_str(), static_cast<long long>(s.deadline_misses),
                on.empty() ? "-" : on.c_str(), off.empty() ? "" : " (off: ", off.empty() ? "" : (off + ")").c_str(),
                heading.c_str());
  std::string line = text;
  if (s.state == "holding") line += " | " + s.hold_reason;
  if (!s.waiting_for.empty() && preparing(s)) line += " | " + s.waiting_for;
  return line;
}

std::string run_summary(const RuntimeStatus& s, const LoopTiming& t, double rate_hz,
                        const std::vector<std::string>& events) {
  char text[512];
  std::snprintf(text, sizeof text,
                "ran %.2f s of controller time in %lld steps at %.1f Hz: %lld deadline misses, %lld holds\n"
                "wake-up lateness  p50 %.3f ms  p99 %.3f ms  max %.3f ms\n"
                "compute per step  p50 %.3f ms  p99 %.3f ms  max %.3f ms\n",
                s.time_s, static_cast<long long>(s.steps), rate_hz, static_cast<long long>(s.deadline_misses),
                static_cast<long long>(s.holds), t.lateness.percentile(50) * 1e3, t.lateness.percentile(99) * 1e3,
                t.lateness.max() * 1e3, t.compute.percentile(50) * 1e3, t.compute.percentile(99) * 1e3,
                t.compute.max() * 1e3);
  std::string out = text;
  for (const std::string& e : events) out += "  " + e + "\n";
  return out;
}

std::string run_summary_json(const RuntimeStatus& s, const LoopTiming& t, double rate_hz, int64_t controller_steps,
                             const std::vector<std::string>& events) {
  auto percentiles = [](const TimingStats& stats) {
    return nlohmann::json{{"p50_ms", stats.percentile(50) * 1e3},
                          {"p99_ms", stats.percentile(99) * 1e3},
                          {"max_ms", stats.max() * 1e3}};
  };
  nlohmann::json j = nlohmann::json::parse(status_json(s));
  j["rate_hz"] = rate_hz;
  j["controller_steps"] = controller_steps;
  j["timed_steps"] = t.lateness.count();
  j["lateness"] = percentiles(t.lateness);
  j["compute"] = percentiles(t.compute);
  j["events"] = events;
  return j.dump(2);
}

}  // namespace locomod::deploy
