#include "core/plugin_checks.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "core/plugin_registry.h"

using locomod::PluginChecks;
using locomod::PluginRegistry;

TEST_CASE("the default checks run the probe here and take any scene", "[plugin_checks]") {
  const PluginChecks checks;
  int runs = 0;
  const auto problems = checks.run_probe("lib.so", [&runs] {
    ++runs;
    return std::vector<std::string>{"a problem"};
  });
  CHECK(runs == 1);
  CHECK(problems == std::vector<std::string>{"a problem"});
  CHECK(checks.scene_problem("/any/scene.json").empty());
}

TEST_CASE("installed checks are the ones load_default gives every behaviour", "[plugin_checks]") {
  const PluginChecks before = locomod::default_plugin_checks();
  std::vector<std::string> probed;
  PluginChecks counting;
  counting.run_probe = [&probed](const std::string& library, const PluginChecks::Probe& probe) {
    probed.push_back(library);
    return probe();
  };
  counting.scene_problem = [](const std::string& path) {
    return path == "obstacle.json" || path.find("/obstacle.json") != std::string::npos ? "refused by the test" : "";
  };
  locomod::install_default_plugin_checks(counting);
  const PluginRegistry registry = PluginRegistry::load_default();
  locomod::install_default_plugin_checks(before);

  REQUIRE(registry.find("posture") != nullptr);
  CHECK(std::count(probed.begin(), probed.end(), registry.get("posture").library_file) == 1);
  const auto with_code = std::count_if(registry.behaviours().begin(), registry.behaviours().end(),
                                       [](const locomod::Behaviour& b) { return b.code != nullptr; });
  CHECK(static_cast<long>(probed.size()) == with_code);  // behaviours without code run no probe
  CHECK(registry.find("obstacle") == nullptr);  // its scene check failed before any code ran
  CHECK(registry.why_missing("obstacle").find("manifest.json: training.scene: refused by the test") != std::string::npos);
}
