#include "core/plugin_package.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/home.h"

using locomod::Behaviour;
using locomod::PluginChecks;
using locomod::resolve_package_files;

namespace fs = std::filesystem;

namespace {

// A behaviour folder of its own under the system's temporary folder, removed at the end.
struct Folder {
  fs::path path;
  Folder() {
    char name[] = "/tmp/locomod-package-XXXXXX";
    path = mkdtemp(name);
  }
  ~Folder() { fs::remove_all(path); }
  void write(const std::string& file, const std::string& text) const { std::ofstream(path / file) << text; }
};

Behaviour manifest_in(const Folder& folder, const std::string& scene, std::vector<std::string> plans = {}) {
  Behaviour b;
  b.name = "packaged";
  b.manifest_file = (folder.path / "manifest.json").string();
  b.scene = scene;
  b.plans = std::move(plans);
  return b;
}

std::string problem(Behaviour b, const Folder& folder, const PluginChecks& checks = {}) {
  try {
    resolve_package_files(b, folder.path.string(), checks);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

const char* kPlan = R"({"format": "locomod.eval", "version": 1, "controller": "run/best_mean.json", "cases": []})";

}  // namespace

TEST_CASE("a scene and a plan beside the manifest are found there first, as paths", "[plugin_package]") {
  const Folder folder;
  folder.write("base.json", "{}");  // shadows environments/base.json for this behaviour
  folder.write("plan.json", kPlan);
  Behaviour b = manifest_in(folder, "base.json", {"plan.json"});
  resolve_package_files(b, folder.path.string(), {});
  CHECK(b.scene == (folder.path / "base.json").string());
  CHECK(b.plans == std::vector<std::string>{(folder.path / "plan.json").string()});
}

TEST_CASE("a scene the folder does not hold is a name under environments/, kept as written", "[plugin_package]") {
  const Folder folder;
  Behaviour b = manifest_in(folder, "obstacle.json");
  resolve_package_files(b, folder.path.string(), {});
  CHECK(b.scene == "obstacle.json");
}

TEST_CASE("a scene found nowhere names the manifest, the field and both folders", "[plugin_package]") {
  const Folder folder;
  const std::string error = problem(manifest_in(folder, "field.json"), folder);
  CHECK(error.find((folder.path / "manifest.json").string() + ": training.scene: 'field.json' is neither in " +
                   folder.path.string() + " nor in ") == 0);
  CHECK(error.find("environments") != std::string::npos);
}

TEST_CASE("the scene check's problem is the manifest's", "[plugin_package]") {
  const Folder folder;
  folder.write("field.json", "{}");
  PluginChecks checks;
  checks.scene_problem = [](const std::string& path) { return path + ": bodies: missing"; };
  CHECK(problem(manifest_in(folder, "field.json"), folder, checks) ==
        (folder.path / "manifest.json").string() + ": training.scene: " + (folder.path / "field.json").string() +
            ": bodies: missing");
}

TEST_CASE("a plan that is missing or no evaluation plan names its index", "[plugin_package]") {
  const Folder folder;
  CHECK(problem(manifest_in(folder, "base.json", {"nope.json"}), folder).find("plans[0]: 'nope.json' is neither in") !=
        std::string::npos);
  folder.write("scene_not_plan.json", R"({"format": "locomod.scene", "version": 1})");
  const std::string error = problem(manifest_in(folder, "base.json", {"scene_not_plan.json"}), folder);
  CHECK(error.find("plans[0]: ") != std::string::npos);
  CHECK(error.find("format") != std::string::npos);
}

TEST_CASE("a file of the scene's name in the working folder does not stand in for the tree's scene",
          "[plugin_package]") {
  const Folder folder, work;
  work.write("obstacle.json", R"({"format": "locomod.weights"})");  // e.g. `locomod weights ... > obstacle.json`
  const fs::path before = fs::current_path();
  fs::current_path(work.path);
  std::string checked;
  PluginChecks checks;
  checks.scene_problem = [&checked](const std::string& path) {
    checked = path;
    return "";
  };
  Behaviour b = manifest_in(folder, "obstacle.json");
  resolve_package_files(b, folder.path.string(), checks);
  fs::current_path(before);
  CHECK(checked == (fs::path(locomod::locomod_home()) / "environments" / "obstacle.json").string());
  CHECK(b.scene == "obstacle.json");
}
