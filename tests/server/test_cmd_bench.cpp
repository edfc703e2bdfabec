#include <catch2/catch.hpp>

#include "process_support.h"
#include "server_test_support.h"

using namespace locomod;

TEST_CASE("locomod bench --json reports speed and memory of a single and a threaded run", "[cmd_bench]") {
  test::TempDir dir("cmd-bench");
  const std::string log = dir.path() + "/bench.log";
  REQUIRE(test::run_locomod({"bench", "--threads", "2", "--seconds", "0.5", "--json"}, log) == 0);
  const std::string text = test::read_text(log);
  const nlohmann::json j = nlohmann::json::parse(text.substr(text.rfind('{')));
  CHECK(j["threads"] == 2);
  CHECK(j["seconds"] == 0.5);
  CHECK(j["physics_rate_hz"] == 240);
  // Speeds depend on the machine; that they were measured at all is what a test can check.
  for (const char* key : {"rtf_single", "rtf_total", "physics_steps_per_s", "peak_rss_mb"}) CHECK(j[key].get<double>() > 0);
}

TEST_CASE("locomod bench refuses a thread count below one", "[cmd_bench]") {
  test::TempDir dir("cmd-bench");
  const std::string log = dir.path() + "/bench.log";
  CHECK(test::run_locomod({"bench", "--threads", "0"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("--threads"));
}
