#include "server/plugin_checks/child_probe.h"

#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <stdexcept>
#include <string>
#include <vector>

using locomod::run_probe_in_child;

TEST_CASE("a probe's problems come back from the child, one per line", "[child_probe]") {
  const auto problems = run_probe_in_child("lib.so", [] {
    return std::vector<std::string>{"first", "second\nwith a newline"};
  });
  CHECK(problems == std::vector<std::string>{"first", "second with a newline"});
  CHECK(run_probe_in_child("lib.so", [] { return std::vector<std::string>{}; }).empty());
}

TEST_CASE("a probe that crashes is one problem naming the library and the signal", "[child_probe]") {
  const auto problems = run_probe_in_child("/plugins/x/libx.so", []() -> std::vector<std::string> {
    raise(SIGSEGV);
    return {};
  });
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].find("crashed with SIGSEGV (Segmentation fault) in /plugins/x/libx.so") != std::string::npos);
}

TEST_CASE("a probe that throws or exits is a problem, not a crash of the caller", "[child_probe]") {
  const auto threw = run_probe_in_child("lib.so", []() -> std::vector<std::string> {
    throw std::runtime_error("bad state");
  });
  CHECK(threw == std::vector<std::string>{"threw: bad state"});
  const auto exited = run_probe_in_child("lib.so", []() -> std::vector<std::string> { _exit(4); });
  REQUIRE(exited.size() == 1);
  CHECK(exited[0].find("exited with status 4 in lib.so") != std::string::npos);
}

TEST_CASE("a probe that never returns is killed at the deadline", "[child_probe]") {
  const auto problems = run_probe_in_child(
      "lib.so",
      []() -> std::vector<std::string> {
        for (;;) pause();
      },
      std::chrono::milliseconds(100));
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].find("did not finish within 100 ms in lib.so (killed)") != std::string::npos);
}
