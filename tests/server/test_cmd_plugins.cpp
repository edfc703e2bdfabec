#include <catch2/catch.hpp>

#include <cstdlib>
#include <set>

#include <nlohmann/json.hpp>

#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

TEST_CASE("locomod plugins --json lists the shipped behaviours (the paper's nine and pipe_balance) and whom they silence", "[cmd_plugins]") {
  test::TempDir dir("cmd-plugins");
  const std::string log = dir.path() + "/plugins.log";
  REQUIRE(test::run_locomod({"plugins", "--json"}, log) == 0);
  const nlohmann::json listing = nlohmann::json::parse(test::read_text(log));
  CHECK(listing["diagnostics"].empty());
  std::set<std::string> names;
  nlohmann::json inhibits;
  for (const auto& plugin : listing["plugins"]) {
    names.insert(plugin["name"].get<std::string>());
    inhibits[plugin["name"].get<std::string>()] = plugin["inhibits"];
  }
  CHECK(names == std::set<std::string>{"base", "obstacle", "posture", "direction", "high", "low", "narrow",
                                       "pipe", "wall", "pipe_balance"});
  // Posture runs with wall (the paper's S2) but not with pipe, low or narrow; direction with pipe.
  CHECK(inhibits["wall"] == nlohmann::json({"direction", "obstacle"}));
  CHECK(inhibits["pipe"] == nlohmann::json({"obstacle", "posture"}));  // direction steers it along the pipe
  CHECK(inhibits["pipe_balance"].empty());  // it runs beside pipe, which silences posture
}

TEST_CASE("locomod plugins prints one block per behaviour with its training defaults", "[cmd_plugins]") {
  test::TempDir dir("cmd-plugins");
  const std::string log = dir.path() + "/plugins.log";
  REQUIRE(test::run_locomod({"plugins"}, log) == 0);
  const std::string text = test::read_text(log);
  CHECK_THAT(text, Catch::Contains("10 behaviour plugins loaded from"));
  CHECK_THAT(text, Catch::Contains("wall (advanced)") && Catch::Contains("inhibits direction,obstacle\n"));
  CHECK_THAT(text, Catch::Contains("base (base)") && Catch::Contains("inhibits none"));
}

TEST_CASE("locomod plugins --strict passes a clean set and fails on any plugin that did not load", "[cmd_plugins]") {
  test::TempDir dir("cmd-plugins");
  const std::string log = dir.path() + "/plugins.log";
  CHECK(test::run_locomod({"plugins", "--strict"}, log) == 0);
  // The crashing fixture: probed in a child, reported, and the shipped ten still listed.
  setenv("LOCOMOD_PLUGIN_PATH", LOCOMOD_TEST_BINARY_DIR "/tests/plugins/fixtures/crashing", 1);
  const int plain = test::run_locomod({"plugins"}, log);
  const std::string listed = test::read_text(log);
  const int strict = test::run_locomod({"plugins", "--strict"}, log);
  unsetenv("LOCOMOD_PLUGIN_PATH");
  CHECK(plain == 0);
  CHECK_THAT(listed, Catch::Contains("10 behaviour plugins loaded from") && Catch::Contains("crashed with SIGSEGV"));
  CHECK(strict == 1);
  CHECK_THAT(test::read_text(log), Catch::Contains("1 behaviour folder did not load (--strict)"));
}
