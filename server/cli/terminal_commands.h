// The terminal as the operator's console while `locomod run` runs: single keys on a terminal
// (module toggles, steering, pause, stop), one command per line from a pipe.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace locomod::cli {

/// Reads stdin on its own thread and hands each command to `post`. On a terminal it switches
/// it to single keys for its lifetime: 1-9 toggle modules[k-1], left/right (or a/d) turn 15
/// degrees, c clears the heading, space pauses or resumes, q stops, ':' reads a typed command.
class TerminalCommands {
 public:
  TerminalCommands(std::vector<std::string> modules, std::function<void(const std::string&)> post);
  ~TerminalCommands();
  TerminalCommands(const TerminalCommands&) = delete;
  TerminalCommands& operator=(const TerminalCommands&) = delete;
  /// The keys, for the start of a run.
  std::string help() const;

 private:
  void read_keys();
  void read_lines();
  std::string key_command(char key, const std::string& escape) const;

  std::vector<std::string> modules_;
  std::function<void(const std::string&)> post_;
  std::atomic<bool> done_{false};
  bool tty_ = false;
  std::thread thread_;
};

}  // namespace locomod::cli
