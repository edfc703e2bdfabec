#include "server/plugin_checks/plugin_isolation.h"

#include <catch2/catch.hpp>

#include <string>

#include "core/plugin_registry.h"

using locomod::PluginRegistry;

namespace {

const std::string kFixtures = LOCOMOD_TEST_BINARY_DIR "/tests/plugins/fixtures";

}  // namespace

TEST_CASE("a plugin whose filter_reset writes through NULL is reported and the others load", "[plugin_isolation]") {
  const PluginRegistry registry =
      PluginRegistry::load_from({LOCOMOD_BUILD_PLUGIN_DIR, kFixtures + "/crashing"}, locomod::isolated_plugin_checks());
  CHECK(registry.find("fixture_crash") == nullptr);
  REQUIRE(registry.find("obstacle") != nullptr);  // a shipped plugin with code: probed in its own child
  REQUIRE(registry.diagnostics().size() == 1);
  const std::string& line = registry.diagnostics()[0];
  CHECK(line.find(kFixtures + "/crashing/fixture_crash/manifest.json: code:") == 0);
  CHECK(line.find("crashed with SIGSEGV") != std::string::npos);
  CHECK(line.find("libfixture_crash.so") != std::string::npos);
  CHECK(registry.why_missing("fixture_crash") == "behaviour 'fixture_crash' did not load: " + line);
}

TEST_CASE("the isolated checks still find what the in-process probe finds", "[plugin_isolation]") {
  const PluginRegistry registry =
      PluginRegistry::load_from({kFixtures + "/mixed"}, locomod::isolated_plugin_checks());
  CHECK(registry.find("fixture") != nullptr);
  bool undeclared = false;
  for (const std::string& line : registry.diagnostics())
    undeclared = undeclared || line.find("filter_reset reads parameter 'gian'") != std::string::npos;
  CHECK(undeclared);
}

TEST_CASE("a scene that is no valid scene is reported naming the manifest field", "[plugin_isolation]") {
  const locomod::PluginChecks checks = locomod::isolated_plugin_checks();
  CHECK(checks.scene_problem(LOCOMOD_TEST_SOURCE_DIR "/environments/base.json").empty());
  const PluginRegistry registry = PluginRegistry::load_from({kFixtures + "/bad_scene"}, checks);
  CHECK(registry.behaviours().empty());
  REQUIRE(registry.diagnostics().size() == 1);
  CHECK(registry.diagnostics()[0].find(kFixtures + "/bad_scene/fixture_bad_scene/manifest.json: training.scene: ") == 0);
  CHECK(registry.diagnostics()[0].find("field.json") != std::string::npos);
}
