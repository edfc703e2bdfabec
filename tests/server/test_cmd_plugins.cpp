#include <catch2/catch.hpp>

#include <set>

#include <nlohmann/json.hpp>

#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

TEST_CASE("locomod plugins --json lists the nine shipped behaviours and whom they silence", "[cmd_plugins]") {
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
                                       "pipe", "wall"});
  // Posture runs with wall (the paper's S2) but not with pipe, low or narrow.
  CHECK(inhibits["wall"] == nlohmann::json({"direction", "obstacle"}));
  CHECK(inhibits["pipe"] == nlohmann::json({"direction", "obstacle", "posture"}));
}

TEST_CASE("locomod plugins prints one block per behaviour with its training defaults", "[cmd_plugins]") {
  test::TempDir dir("cmd-plugins");
  const std::string log = dir.path() + "/plugins.log";
  REQUIRE(test::run_locomod({"plugins"}, log) == 0);
  const std::string text = test::read_text(log);
  CHECK_THAT(text, Catch::Contains("9 behaviour plugins loaded from"));
  CHECK_THAT(text, Catch::Contains("wall (advanced)") && Catch::Contains("inhibits direction,obstacle\n"));
  CHECK_THAT(text, Catch::Contains("base (base)") && Catch::Contains("inhibits none"));
}
