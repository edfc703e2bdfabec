#include <catch2/catch.hpp>

#include <cmath>

#include "server/deploy/runtime_command.h"

using namespace locomod::deploy;
using K = RuntimeCommand::Kind;

TEST_CASE("runtime commands parse into their kind, module and value", "[runtime_command]") {
  CHECK(parse_runtime_command("disable obstacle").kind == K::Disable);
  CHECK(parse_runtime_command("  remove   posture ").module == "posture");
  CHECK(parse_runtime_command("activate high").value == 1.0);
  CHECK(parse_runtime_command("activate high 0.4").value == 0.4);
  CHECK(parse_runtime_command("heading 90").value == Approx(M_PI / 2));
  CHECK(parse_runtime_command("turn -15").kind == K::Turn);
  CHECK(parse_runtime_command("heading off").kind == K::HeadingOff);
  CHECK(parse_runtime_command("heading follow").kind == K::HeadingFollow);
  CHECK(parse_runtime_command("toggle-pause").kind == K::TogglePause);
  CHECK(parse_runtime_command("stop").kind == K::Stop);
}

TEST_CASE("a malformed runtime command says what was expected", "[runtime_command]") {
  CHECK_THROWS_WITH(parse_runtime_command(""), Catch::Contains("empty command"));
  CHECK_THROWS_WITH(parse_runtime_command("fly"), Catch::Contains("unknown command 'fly'"));
  CHECK_THROWS_WITH(parse_runtime_command("disable"), Catch::Contains("expected 1 argument after 'disable'"));
  CHECK_THROWS_WITH(parse_runtime_command("heading north"), Catch::Contains("'north' is not a number"));
  CHECK_THROWS_WITH(parse_runtime_command("heading nan"), Catch::Contains("is not a number"));
  CHECK_THROWS_WITH(parse_runtime_command("stop now"), Catch::Contains("expected 0 arguments"));
  CHECK(std::string(runtime_command_help()).find("toggle-pause") != std::string::npos);
}
