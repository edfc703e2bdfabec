#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/home.h"

using namespace locomod;

TEST_CASE("bare names resolve under LOCOMOD_HOME, paths stay as given") {
  setenv("LOCOMOD_HOME", "/some/home", 1);
  CHECK(locomod_home() == "/some/home");
  CHECK(resolve_data_file("obstacle", "environments") == "/some/home/environments/obstacle.json");
  CHECK(resolve_data_file("obstacle.json", "environments") == "/some/home/environments/obstacle.json");
  CHECK(resolve_data_file("my/scene.json", "environments") == "my/scene.json");
  unsetenv("LOCOMOD_HOME");
  CHECK(locomod_home() == LOCOMOD_DEFAULT_HOME);
}

TEST_CASE("a relative path is looked up in each folder in turn, an absolute one as it is") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("locomod_test_home_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "near" / "w");
  fs::create_directories(root / "far" / "w");
  std::ofstream(root / "far" / "w" / "only_far.json") << "{}";
  std::ofstream(root / "near" / "w" / "both.json") << "{}";
  std::ofstream(root / "far" / "w" / "both.json") << "{}";
  const std::vector<std::string> folders{(root / "near").string(), (root / "far").string()};

  CHECK(find_in_folders("w/only_far.json", folders) == (root / "far" / "w" / "only_far.json").string());
  CHECK(find_in_folders("w/both.json", folders) == (root / "near" / "w" / "both.json").string());
  CHECK(find_in_folders("w/../w/both.json", folders) == (root / "near" / "w" / "both.json").string());
  CHECK(find_in_folders("w/missing.json", folders).empty());
  CHECK(find_in_folders("w", folders).empty());  // a folder is not a file...
  CHECK(find_in_folders("w", folders, true) == (root / "near" / "w").string());  // ...unless asked for
  const std::string absolute = (root / "far" / "w" / "both.json").string();
  CHECK(find_in_folders(absolute, {}) == absolute);
  fs::remove_all(root);
}

TEST_CASE("messages can name files relative to a folder") {
  CHECK(without_folder("/some/home/weights/a.json: field 'x': bad; /some/home/b", "/some/home/") ==
        "weights/a.json: field 'x': bad; b");
  CHECK(without_folder("/some/home/a.json", "/some/./home") == "a.json");
  CHECK(without_folder("/other/home/a.json", "/some/home") == "/other/home/a.json");
}

TEST_CASE("data is looked for in the current folder, LOCOMOD_PATH, the XDG data home, then the home") {
  setenv("LOCOMOD_PATH", "/lab/a::/lab/b", 1);
  setenv("XDG_DATA_HOME", "/xdg", 1);
  setenv("LOCOMOD_HOME", "/shipped", 1);
  CHECK(data_search_path() == std::vector<std::string>{".", "/lab/a", "/lab/b", "/xdg/locomod", "/shipped"});
  unsetenv("XDG_DATA_HOME");
  setenv("HOME", "/home/user", 1);
  unsetenv("LOCOMOD_PATH");
  CHECK(data_search_path() == std::vector<std::string>{".", "/home/user/.local/share/locomod", "/shipped"});
  unsetenv("LOCOMOD_HOME");
}

TEST_CASE("a user's data folder comes before the shipped one for bare names") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("locomod_test_search_" + std::to_string(::getpid()));
  fs::create_directories(root / "environments");
  std::ofstream(root / "environments" / "obstacle.json") << "{}";
  setenv("LOCOMOD_PATH", root.c_str(), 1);
  CHECK(resolve_data_file("obstacle", "environments") == (root / "environments" / "obstacle.json").string());
  // Not there: the shipped one, as before.
  CHECK(resolve_data_file("base", "environments") == std::string(LOCOMOD_DEFAULT_HOME) + "/environments/base.json");
  unsetenv("LOCOMOD_PATH");
  fs::remove_all(root);
}

TEST_CASE("a folder in the working directory named like a scene does not hide the scene") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("locomod_test_shadow_" + std::to_string(::getpid()));
  fs::create_directories(root / "base");
  const fs::path before = fs::current_path();
  fs::current_path(root);
  setenv("LOCOMOD_HOME", "/shipped", 1);
  CHECK(resolve_data_file("base", "environments") == "/shipped/environments/base.json");
  std::ofstream("obstacle") << "{}";  // a file of that name is the user's file, as before
  CHECK(resolve_data_file("obstacle", "environments") == "obstacle");
  unsetenv("LOCOMOD_HOME");
  fs::current_path(before);
  fs::remove_all(root);
}

TEST_CASE("run from a build tree, locomod uses the source tree and the build's plugins") {
  CHECK(install_prefix().empty());
  CHECK(plugin_home() == LOCOMOD_BUILD_PLUGIN_DIR);
}
