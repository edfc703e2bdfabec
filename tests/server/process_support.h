// Child processes of the locomod executable for end-to-end tests: start, wait for, kill.
#pragma once

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>

#include "server/cluster/redis_connection.h"

namespace locomod::test {

inline std::string locomod_exe() { return std::string(LOCOMOD_TEST_BINARY_DIR) + "/locomod"; }

/// A free TCP port on 127.0.0.1, picked by the kernel (bound once, then released).
inline int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  close(s);
  return ntohs(a.sin_port);
}

/// A running child; killed with SIGKILL when it goes out of scope, so no test leaves one behind.
class Child {
 public:
  /// Runs locomod with `args`, stdout and stderr appended to `log`.
  Child(const std::vector<std::string>& args, const std::string& log) : Child(locomod_exe(), args, log) {}
  /// Runs the program `exe` (a path, or a name looked up in PATH).
  Child(const std::string& exe, const std::vector<std::string>& args, const std::string& log) {
    // Unflushed output of the test would otherwise be written again by the child.
    std::fflush(stdout);
    std::fflush(stderr);
    pid_ = fork();
    if (pid_ == 0) {
      std::vector<char*> argv{const_cast<char*>(exe.c_str())};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      if (!freopen(log.c_str(), "a", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
      execvp(exe.c_str(), argv.data());
      _exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0) kill_now();
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  /// SIGKILL and reap.
  void kill_now() {
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  /// Sends `sig` and waits for the exit; returns the exit status (or 128 + signal).
  int stop(int sig = SIGTERM) {
    ::kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  /// Waits up to `timeout` for the child to exit by itself; returns its status or -1.
  int wait_exit(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
};

/// Runs locomod to completion (at most `timeout`); returns its exit status, -1 on timeout.
inline int run_locomod(const std::vector<std::string>& args, const std::string& log,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(60000)) {
  Child c(args, log);
  return c.wait_exit(timeout);
}

/// The whole content of a (log) file.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Waits until GET /health on 127.0.0.1:port answers (any status); false after `timeout`.
inline bool wait_for_server(int port, std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    httplib::Client c("127.0.0.1", port);
    c.set_connection_timeout(std::chrono::milliseconds(200));
    if (c.Get("/health")) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// The Redis URL the tests may use (LOCOMOD_TEST_REDIS_URL), or "" when unset.
inline std::string test_redis_url() {
  const char* url = std::getenv("LOCOMOD_TEST_REDIS_URL");
  return url ? url : "";
}

/// The test Redis with database `db` selected and emptied, or "" (the caller then skips) when
/// LOCOMOD_TEST_REDIS_URL is unset or nothing answers there. Each test case uses its own
/// database (ctest runs cases in parallel), so no two see each other's task streams; in use:
/// 1-8 and 10-12 by tests/server, 15 by bench_server.
inline std::string redis_for_tests(int db) {
  const std::string base = test_redis_url();
  if (base.empty()) return "";
  const std::string url = base + "/" + std::to_string(db);
  try {
    RedisConnection redis(url, 1.0);
    redis.command({"FLUSHDB"});
    return url;
  } catch (const std::exception&) {
    return "";
  }
}

#define LOCOMOD_SKIP_WITHOUT_REDIS(url)                                                                   \
  if ((url).empty()) {                                                                                    \
    WARN("skipped: no Redis at LOCOMOD_TEST_REDIS_URL (e.g. redis://127.0.0.1:6390; .ci/run starts one)"); \
    return;                                                                                               \
  }

}  // namespace locomod::test
