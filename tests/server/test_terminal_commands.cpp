#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "server/cli/terminal_commands.h"

using locomod::cli::TerminalCommands;

TEST_CASE("from a pipe, the terminal reader posts one command per line and ignores empty ones",
          "[terminal_commands]") {
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  const int saved_stdin = dup(STDIN_FILENO);
  dup2(fds[0], STDIN_FILENO);
  std::mutex mutex;
  std::vector<std::string> posted;
  {
    TerminalCommands console({"obstacle"}, [&](const std::string& c) {
      std::lock_guard<std::mutex> lock(mutex);
      posted.push_back(c);
    });
    CHECK_THAT(console.help(), Catch::Contains("one per line"));
    const std::string input = "disable obstacle\n\nheading 30\n";
    REQUIRE(write(fds[1], input.data(), input.size()) == ssize_t(input.size()));
    for (int i = 0; i < 200; ++i) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (posted.size() == 2) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  dup2(saved_stdin, STDIN_FILENO);
  close(saved_stdin);
  close(fds[0]);
  close(fds[1]);
  CHECK(posted == std::vector<std::string>{"disable obstacle", "heading 30"});
}
