#include "server/plugin_checks/child_probe.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace locomod {

namespace {

const char* kWhat = "the load check (filter_reset and reward_term on a 4-leg probe robot)";

// The child's whole life: run the probe, write one problem a line, leave without running the
// parent's exit handlers or flushing its buffers twice. A crash must end the child with its
// signal, which the parent reports: handlers inherited from the parent (a test framework's, a
// crash reporter's) would report it as the parent's own failure and exit otherwise.
[[noreturn]] void child(int out, const PluginChecks::Probe& probe) {
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP}) signal(sig, SIG_DFL);
  std::string text;
  int status = 0;
  try {
    for (std::string problem : probe()) {
      for (char& c : problem)
        if (c == '\n') c = ' ';
      text += problem + "\n";
    }
  } catch (const std::exception& e) {
    text = std::string("threw: ") + e.what() + "\n";
  }
  for (size_t at = 0; at < text.size();) {
    const ssize_t n = write(out, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      status = 3;
      break;
    }
    at += static_cast<size_t>(n);
  }
  _exit(status);
}

// Everything the child writes until it closes the pipe, or until `deadline` passes (returns false).
bool read_all(int in, std::chrono::milliseconds deadline, std::string& text) {
  const auto end = std::chrono::steady_clock::now() + deadline;
  char buffer[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{in, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return ready == 0 ? false : true;
    const ssize_t n = read(in, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    text.append(buffer, static_cast<size_t>(n));
  }
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  for (size_t at = 0, next; at < text.size(); at = next + 1) {
    next = text.find('\n', at);
    if (next == std::string::npos) next = text.size();
    if (next > at) out.push_back(text.substr(at, next - at));
  }
  return out;
}

}  // namespace

std::vector<std::string> run_probe_in_child(const std::string& library, const PluginChecks::Probe& probe,
                                            std::chrono::milliseconds deadline) {
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) throw std::runtime_error(library + ": cannot start its load check: " + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) {
    close(pipe_ends[0]);
    close(pipe_ends[1]);
    throw std::runtime_error(library + ": cannot start its load check: " + std::strerror(errno));
  }
  if (pid == 0) {
    close(pipe_ends[0]);
    child(pipe_ends[1], probe);
  }
  close(pipe_ends[1]);
  std::string text;
  const bool finished = read_all(pipe_ends[0], deadline, text);
  close(pipe_ends[0]);
  if (!finished) kill(pid, SIGKILL);
  const int status = wait_for(pid);
  if (!finished)
    return {"code: " + std::string(kWhat) + " did not finish within " + std::to_string(deadline.count()) +
            " ms in " + library + " (killed)"};
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = sigabbrev_np(sig);
    return {"code: " + std::string(kWhat) + " crashed with " + (name ? "SIG" + std::string(name) : "signal " + std::to_string(sig)) +
            " (" + strsignal(sig) + ") in " + library};
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return {"code: " + std::string(kWhat) + " exited with status " + std::to_string(WEXITSTATUS(status)) + " in " + library};
  return lines(text);
}

}  // namespace locomod
