#include "core/plugin_json.h"

#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("describe_plugin lists defaults, params with docs and reward terms with formulas", "[plugin_json]") {
  const nlohmann::json d = describe_plugin(shipped("narrow"));
  CHECK(d["name"] == "narrow");
  CHECK(d["kind"] == "advanced");
  CHECK(d["scene"] == "narrow.json");
  CHECK(d["rollout_seconds"] == 6.0);
  CHECK(d["noise_sigma"] == 0.06);
  CHECK(d["inhibits"] == nlohmann::json{"posture", "obstacle"});
  CHECK(d["filter"] == "activation");
  CHECK(d["library"].is_null());
  REQUIRE(d["reward"].size() == 4);
  CHECK(d["reward"][2]["term"] == "width");
  CHECK(d["reward"][2]["formula"] == "-w_width * (width_max_m - width_ref * robot_width_m)");
  REQUIRE(d["params"].size() == shipped("narrow").params.size());
  CHECK(d["params"][0]["name"] == "w_distance");
  CHECK(d["params"][0]["default"] == 3.0);
  CHECK(!d["params"][0]["doc"].get<std::string>().empty());
  CHECK(describe_plugin(shipped("base"))["inhibits"] == nlohmann::json::array());
  CHECK(describe_plugin(shipped("obstacle"))["filter"] == "code");
}

TEST_CASE("describe_registry lists files, folders, common quantities and diagnostics", "[plugin_json]") {
  const std::string mixed = LOCOMOD_TEST_FIXTURE_DIR "/mixed";
  const PluginRegistry registry = PluginRegistry::load_from({mixed});
  const nlohmann::json d = describe_registry(registry);
  CHECK(d["folders"] == nlohmann::json{mixed});
  REQUIRE(d["plugins"].size() == 2);  // the one named "base" and the good fixture
  CHECK(d["plugins"][0]["manifest"] == mixed + "/base/manifest.json");
  CHECK(d["plugins"][1]["library"] == mixed + "/fixture/libfixture.so");
  CHECK(d["plugins"][1]["reward"][0] == nlohmann::json{{"term", "distance"}, {"code", true}, {"doc", ""}});
  CHECK(d["common_quantities"].contains("instability"));
  CHECK(d["diagnostics"].size() == 8);
}
