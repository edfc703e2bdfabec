#include <catch2/catch.hpp>

#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/deploy/status_reporter.h"

using namespace locomod::deploy;

TEST_CASE("the status goes from a thread of its own, as JSON, the last offered included", "[status_reporter]") {
  std::mutex m;
  std::vector<std::string> sent;
  std::thread::id sender;
  {
    StatusReporter reporter([&](const std::string& json) {
      std::lock_guard<std::mutex> lock(m);
      sent.push_back(json);
      sender = std::this_thread::get_id();
    });
    RuntimeStatus s;
    s.state = "holding";
    s.steps = 7;
    s.hold_reason = "imu on /imu silent for 0.040 s (limit 0.033 s)";
    s.heading_error_deg = -30;
    s.heading_source = "operator";
    s.modules = {{"obstacle", true, false, 1.0, "command"}};
    while (!reporter.offer(s)) std::this_thread::yield();
    reporter.flush();
    std::lock_guard<std::mutex> lock(m);
    REQUIRE(sent.size() == 1);
    CHECK(sender != std::this_thread::get_id());
    const nlohmann::json j = nlohmann::json::parse(sent[0]);
    CHECK(j["state"] == "holding");
    CHECK(j["hold_reason"] == s.hold_reason);
    CHECK(j["heading_error_deg"] == -30);
    CHECK(j["heading_source"] == "operator");
    CHECK(j["modules"][0]["enabled"] == false);
    CHECK(j["modules"][0]["off_because"] == "command");
    CHECK_FALSE(j.contains("waiting_for"));
    s.state = "stopped";
    s.steps = 8;
    while (!reporter.offer(s)) std::this_thread::yield();
  }  // the reporter ends: what was offered last went out first
  REQUIRE(sent.size() >= 2);
  CHECK(nlohmann::json::parse(sent.back())["state"] == "stopped");
}
