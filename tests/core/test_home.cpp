#include <catch2/catch.hpp>

#include <cstdlib>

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
