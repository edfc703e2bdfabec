#include <catch2/catch.hpp>

#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/deploy/runtime_report.h"

using namespace locomod::deploy;

namespace {

RuntimeStatus holding() {
  RuntimeStatus s;
  s.state = "holding";
  s.time_s = 12.5;
  s.steps = 800;
  s.deadline_misses = 2;
  s.holds = 1;
  s.hold_reason = "imu on /imu silent for 0.040 s";
  s.heading_error_deg = 3.4;
  s.modules = {{"obstacle", true, true, 1.0, ""}, {"posture", true, false, 1.0, "command"}};
  return s;
}

}  // namespace

TEST_CASE("events carry controller time and wall time, are logged and kept", "[runtime_report]") {
  std::vector<std::string> logged;
  EventLog log([&](const std::string& l) { logged.push_back(l); });
  log.note(1.5, "paused: the neutral stance");
  log.say("waiting: imu on /imu never heard from");
  REQUIRE(log.events().size() == 1);
  CHECK(std::regex_match(log.events()[0], std::regex(R"(at 1\.50 s \(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3}\): paused: the neutral stance)")));
  CHECK(logged == std::vector<std::string>{log.events()[0], "waiting: imu on /imu never heard from"});
}

TEST_CASE("the status line names the state, the modules on and off, the heading error and the hold",
          "[runtime_report]") {
  const std::string line = status_line(holding(), 59.9);
  CHECK(line.find("t    12.5 s |  59.9 Hz | holding  | misses 2 | modules obstacle (off: posture) | heading error 3 deg") ==
        0);
  CHECK(line.find("| imu on /imu silent for 0.040 s") != std::string::npos);
  RuntimeStatus waiting;
  waiting.state = "waiting";
  waiting.waiting_for = "joint_states on /joint_states never heard from";
  CHECK(status_line(waiting, 0).find("modules - | heading error - | joint_states on /joint_states") !=
        std::string::npos);
}

TEST_CASE("the summary gives steps, misses, holds, timing percentiles and the events", "[runtime_report]") {
  LoopTiming t;
  for (int i = 1; i <= 100; ++i) t.lateness.add(i * 1e-5);
  t.compute.add(2e-4);
  const std::vector<std::string> events = {"at 1.00 s (...): holding the neutral stance"};
  const std::string text = run_summary(holding(), t, 60, events);
  CHECK(text.find("ran 12.50 s of controller time in 800 steps at 60.0 Hz: 2 deadline misses, 1 holds") == 0);
  CHECK(text.find("max 1.000 ms") != std::string::npos);
  CHECK(text.find("  at 1.00 s (...): holding") != std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(run_summary_json(holding(), t, 60, 700, events));
  CHECK(j["state"] == "holding");
  CHECK(j["controller_steps"] == 700);
  CHECK(j["timed_steps"] == 100);
  CHECK(j["lateness"]["max_ms"].get<double>() == Approx(1.0));
  CHECK(j["events"].size() == 1);
}
