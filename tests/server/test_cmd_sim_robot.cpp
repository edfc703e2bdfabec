#include <catch2/catch.hpp>

#include "process_support.h"
#include "server_test_support.h"

using namespace locomod;

TEST_CASE("locomod sim-robot refuses a bad fault, command or scene before it connects, naming it",
          "[cmd_sim_robot]") {
  test::TempDir dir("cmd-sim-robot");
  struct Bad {
    std::vector<std::string> args;
    const char* says;
  };
  const std::vector<Bad> cases = {
      {{"--scene", "base", "--fault", "melt@2"}, "fault 'melt@2': kind is silent, imu-silent"},
      {{"--scene", "base", "--at", "soon:stop"}, "command 'soon:stop': 'soon' is not a time in seconds"},
      {{"--scene", "no_such_scene"}, "no_such_scene"},
      {{"--scene", "base", "--bridge", "serial"}, "--bridge 'serial': the bridges are: ros"},
  };
  for (const Bad& b : cases) {
    const std::string log = dir.path() + "/bad.log";
    std::vector<std::string> args = {"sim-robot"};
    args.insert(args.end(), b.args.begin(), b.args.end());
    INFO(b.says);
    CHECK(test::run_locomod(args, log, std::chrono::milliseconds(20000)) != 0);
    CHECK_THAT(test::read_text(log), Catch::Contains(b.says));
    std::remove(log.c_str());
  }
}
