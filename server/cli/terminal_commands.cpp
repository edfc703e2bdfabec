#include "server/cli/terminal_commands.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>

namespace locomod::cli {
namespace {

termios saved_terminal{};

// Waits up to 100 ms for stdin; false on timeout, so the reader can see that it should end.
bool readable() {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  return poll(&p, 1, 100) > 0;
}

}  // namespace

TerminalCommands::TerminalCommands(std::vector<std::string> modules, std::function<void(const std::string&)> post)
    : modules_(std::move(modules)), post_(std::move(post)), tty_(isatty(STDIN_FILENO) != 0) {
  if (tty_ && tcgetattr(STDIN_FILENO, &saved_terminal) == 0) {
    termios keys = saved_terminal;
    keys.c_lflag &= ~(ICANON | ECHO);
    keys.c_cc[VMIN] = 1;
    keys.c_cc[VTIME] = 0;
    tcsetattr(STDIN_FILENO, TCSANOW, &keys);
  }
  thread_ = std::thread([this] { tty_ ? read_keys() : read_lines(); });
}

TerminalCommands::~TerminalCommands() {
  done_ = true;
  thread_.join();
  if (tty_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_terminal);
}

std::string TerminalCommands::help() const {
  if (!tty_) return "commands: one per line on stdin (docs/deploy.md)";
  std::string h = "keys:";
  for (size_t i = 0; i < modules_.size() && i < 9; ++i) h += " " + std::to_string(i + 1) + " toggle " + modules_[i] + ",";
  return h + " left/right turn 15 deg, c heading off, space pause/resume, q stop, : type a command";
}

std::string TerminalCommands::key_command(char key, const std::string& escape) const {
  if (escape == "[D" || key == 'a') return "turn 15";
  if (escape == "[C" || key == 'd') return "turn -15";
  if (key >= '1' && key <= '9' && size_t(key - '1') < modules_.size()) return "toggle " + modules_[key - '1'];
  if (key == 'c') return "heading off";
  if (key == ' ') return "toggle-pause";
  if (key == 'q') return "stop";
  return "";
}

void TerminalCommands::read_keys() {
  while (!done_) {
    if (!readable()) continue;
    char key = 0;
    if (read(STDIN_FILENO, &key, 1) != 1) return;
    std::string escape;
    if (key == 27) {  // an arrow key: ESC [ C or ESC [ D
      char seq[2] = {0, 0};
      if (readable() && read(STDIN_FILENO, &seq[0], 1) == 1 && readable() && read(STDIN_FILENO, &seq[1], 1) == 1)
        escape.assign(seq, 2);
    }
    if (key == ':') {
      std::fprintf(stderr, "\ncommand: ");
      std::string line;
      for (char c = 0; !done_ && read(STDIN_FILENO, &c, 1) == 1 && c != '\n';) {
        line += c;
        std::fputc(c, stderr);
      }
      std::fputc('\n', stderr);
      if (!line.empty()) post_(line);
      continue;
    }
    const std::string command = key_command(key, escape);
    if (!command.empty()) post_(command);
  }
}

void TerminalCommands::read_lines() {
  std::string line;
  while (!done_) {
    if (!readable()) continue;
    char c = 0;
    const ssize_t n = read(STDIN_FILENO, &c, 1);
    if (n <= 0) return;  // end of input: the run goes on
    if (c != '\n') {
      line += c;
      continue;
    }
    if (!line.empty()) post_(line);
    line.clear();
  }
}

}  // namespace locomod::cli
