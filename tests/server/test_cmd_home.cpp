#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

TEST_CASE("locomod home prints the search path in order and which shipped names a user's folder hides", "[cmd_home]") {
  test::TempDir dir("cmd-home");
  std::filesystem::create_directories(dir.path() + "/lab/robots");
  std::ofstream(dir.path() + "/lab/robots/morf.json") << "{}";
  const std::string log = dir.path() + "/home.log";
  setenv("LOCOMOD_PATH", (dir.path() + "/lab").c_str(), 1);
  const int status = test::run_locomod({"home"}, log);
  unsetenv("LOCOMOD_PATH");
  REQUIRE(status == 0);
  const std::string text = test::read_text(log);
  CHECK_THAT(text, Catch::Contains("built from the source tree " LOCOMOD_DEFAULT_HOME));
  const size_t lab = text.find("2. " + std::filesystem::absolute(dir.path() + "/lab").lexically_normal().string());
  const size_t home = text.find(LOCOMOD_DEFAULT_HOME "\nrobots/");
  CHECK(lab != std::string::npos);
  CHECK(home != std::string::npos);
  CHECK(lab < home);
  CHECK_THAT(text, Catch::Contains("robots/ from 2: morf\n"));
  CHECK_THAT(text, Catch::Contains("(hidden by an earlier folder: morf)"));
  CHECK_THAT(text, Catch::Contains(LOCOMOD_BUILD_PLUGIN_DIR ": base, direction, high"));
}
