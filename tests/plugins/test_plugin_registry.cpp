#include "core/plugin_registry.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/plugins/shipped_plugins.h"

using locomod::Behaviour;
using locomod::PluginRegistry;
using locomod::test::shipped_names;

namespace {

const std::string kMixed = LOCOMOD_TEST_FIXTURE_DIR "/mixed";
const std::string kPath = LOCOMOD_TEST_FIXTURE_DIR "/path";

// The one diagnostic that names `file`; fails the test unless there is exactly one.
std::string diagnostic_for(const PluginRegistry& registry, const std::string& file) {
  std::vector<std::string> found;
  for (const std::string& line : registry.diagnostics()) {
    if (line.find(file) != std::string::npos) found.push_back(line);
  }
  INFO(file);
  REQUIRE(found.size() == 1);
  return found.front();
}

std::vector<std::string> names(const PluginRegistry& registry) {
  std::vector<std::string> result;
  for (const Behaviour& b : registry.behaviours()) result.push_back(b.name);
  return result;
}

}  // namespace

TEST_CASE("broken behaviours each give a diagnostic and the good ones still load", "[plugin_registry]") {
  const PluginRegistry registry = PluginRegistry::load_from({LOCOMOD_BUILD_PLUGIN_DIR, kMixed});

  REQUIRE(registry.find("fixture") != nullptr);
  CHECK(registry.get("fixture").manifest_file == kMixed + "/fixture/manifest.json");
  CHECK(registry.get("fixture").library_file == kMixed + "/fixture/libfixture.so");
  CHECK(registry.behaviours().size() == shipped_names().size() + 1);  // the shipped ones + the good fixture
  CHECK(registry.diagnostics().size() == 9);

  CHECK(diagnostic_for(registry, "libfixture_wrong_abi.so").find("abi_version") != std::string::npos);
  CHECK(diagnostic_for(registry, "libfixture_old_abi.so").find("ABI 3") != std::string::npos);
  CHECK(diagnostic_for(registry, "libfixture_no_entry.so").find("no entry point") != std::string::npos);
  CHECK(diagnostic_for(registry, "libfixture_not_elf.so").find("cannot load") != std::string::npos);
  CHECK(diagnostic_for(registry, "fixture_undeclared/manifest.json")
            .find("filter_reset reads parameter 'gian', which the manifest does not declare") != std::string::npos);
  CHECK(diagnostic_for(registry, "fixture_bad_formula/manifest.json")
            .find("reward[1] (slip).formula: bad expression '-slipp': unknown name 'slipp'") != std::string::npos);
  CHECK(diagnostic_for(registry, "fixture_no_library/manifest.json").find("asks for code") != std::string::npos);
  CHECK(diagnostic_for(registry, "fixture_broken_json/manifest.json").find("line") != std::string::npos);
  const std::string duplicate = diagnostic_for(registry, "mixed/base/manifest.json");
  CHECK(duplicate.find("duplicate behaviour name 'base'") != std::string::npos);
  CHECK(duplicate.find(registry.get("base").manifest_file) != std::string::npos);
}

TEST_CASE("for a duplicate name the first folder wins", "[plugin_registry]") {
  const PluginRegistry registry = PluginRegistry::load_from({kMixed, LOCOMOD_BUILD_PLUGIN_DIR});
  CHECK(registry.get("base").manifest_file == kMixed + "/base/manifest.json");
  CHECK(diagnostic_for(registry, LOCOMOD_BUILD_PLUGIN_DIR "/base/manifest.json").find("duplicate") != std::string::npos);
}

TEST_CASE("a folder that is itself a behaviour loads, listed twice it is no duplicate", "[plugin_registry]") {
  const PluginRegistry registry = PluginRegistry::load_from({kPath, kPath + "/", kPath + "/fixture_on_path"});
  CHECK(names(registry) == std::vector<std::string>{"fixture_on_path"});
  CHECK(registry.diagnostics().empty());
}

TEST_CASE("a missing folder is a diagnostic, not a failure", "[plugin_registry]") {
  const PluginRegistry registry = PluginRegistry::load_from({kPath + "/nope", kPath});
  CHECK(names(registry) == std::vector<std::string>{"fixture_on_path"});
  REQUIRE(registry.diagnostics().size() == 1);
  CHECK(registry.diagnostics()[0].find(kPath + "/nope: plugin folder not readable") == 0);
}

TEST_CASE("load_default searches the build folder, then LOCOMOD_PLUGIN_PATH", "[plugin_registry]") {
  setenv("LOCOMOD_PLUGIN_PATH", ("::" + kPath + ":").c_str(), 1);
  const std::vector<std::string> folders = PluginRegistry::default_folders();
  const PluginRegistry registry = PluginRegistry::load_default();
  unsetenv("LOCOMOD_PLUGIN_PATH");

  CHECK(folders == std::vector<std::string>{LOCOMOD_BUILD_PLUGIN_DIR, kPath});
  CHECK(registry.find("fixture_on_path") != nullptr);
  CHECK(registry.find("base") != nullptr);
  CHECK(registry.diagnostics().empty());
}

TEST_CASE("get of an unknown behaviour names the known ones", "[plugin_registry]") {
  const PluginRegistry registry = PluginRegistry::load_from({kPath});
  CHECK(registry.find("walk") == nullptr);
  CHECK_THROWS_WITH(registry.get("walk"),
                    "unknown behaviour 'walk' (loaded: fixture_on_path)");
  CHECK(PluginRegistry::load_from({}).known_names() == "none");
}

TEST_CASE("behaviours and their code stay valid when the registry is moved", "[plugin_registry]") {
  PluginRegistry first = PluginRegistry::load_from({kPath});
  const Behaviour* before = first.find("fixture_on_path");
  const PluginRegistry moved = std::move(first);
  CHECK(moved.find("fixture_on_path") == before);
  CHECK(std::string(before->code->abi().name) == "fixture_on_path");
}

TEST_CASE("a behaviour is found by its aliases too, its own name first", "[plugin_registry]") {
  const PluginRegistry& shipped = locomod::test::shipped_plugins();
  REQUIRE(shipped.find("tilt") != nullptr);  // the original implementation's name of posture
  CHECK(shipped.find("tilt") == shipped.find("posture"));
  CHECK(shipped.find("tilt")->name == "posture");
}
