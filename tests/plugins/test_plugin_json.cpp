#include "core/plugin_json.h"

#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("describe_plugin lists defaults, params with docs and reward terms", "[plugin_json]") {
  const nlohmann::json d = describe_plugin(shipped("narrow"));
  CHECK(d["name"] == "narrow");
  CHECK(d["kind"] == "advanced");
  CHECK(d["scene"] == "narrow.json");
  CHECK(d["rollout_seconds"] == 6.0);
  CHECK(d["noise_sigma"] == 0.06);
  CHECK(d["inhibits"] == nlohmann::json{"posture", "obstacle"});
  CHECK(d["has_filter"] == true);
  CHECK(d["reward_terms"] == nlohmann::json{"distance", "stability", "width", "slip"});
  REQUIRE(d["params"].size() == shipped("narrow").param_count);
  CHECK(d["params"][0]["name"] == "w_distance");
  CHECK(d["params"][0]["default"] == 3.0);
  CHECK(!d["params"][0]["doc"].get<std::string>().empty());
  CHECK(describe_plugin(shipped("base"))["inhibits"] == nlohmann::json::array());
}

TEST_CASE("describe_registry lists files, folders and diagnostics", "[plugin_json]") {
  const std::string mixed = LOCOMOD_TEST_FIXTURE_DIR "/mixed";
  const PluginRegistry registry = PluginRegistry::load_from({mixed});
  const nlohmann::json d = describe_registry(registry);
  CHECK(d["folders"] == nlohmann::json{mixed});
  REQUIRE(d["plugins"].size() == 2);  // the good fixture and the one named "base"
  CHECK(d["plugins"][0]["file"] == mixed + "/libfixture_duplicate.so");
  CHECK(d["diagnostics"].size() == 3);
}
