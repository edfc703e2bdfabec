// The commands a running controller takes online, as text: typed at the terminal, sent on the
// bridge's command topic, or bound to a joystick button in the robot file.
#pragma once

#include <string>

namespace locomod::deploy {

/// One parsed command. Module commands name a module of the controller; heading and turn are
/// in degrees on the wire and radians here.
struct RuntimeCommand {
  enum class Kind {
    Enable,       // enable M: the module contributes again
    Disable,      // disable M: its filter keeps running, it stops contributing
    Toggle,       // toggle M: enable when disabled, else disable
    Remove,       // remove M: out of the network (the paper's sensor fault)
    Add,          // add M: back in, from the controller file, with a fresh filter
    Activate,     // activate M [VALUE]: an advanced module's high-level command (default 1)
    Deactivate,   // deactivate M: its command to 0
    Heading,      // heading DEG: target heading, world yaw
    Turn,         // turn DEG: target heading DEG to the left of where the robot faces now
    HeadingOff,   // heading off: no target; the direction module rests
    HeadingFollow,  // heading follow: the heading topic's target again (heading_arbiter.h)
    Pause,        // pause: the neutral stance, the controller frozen
    Resume,       // resume: walk on from where it was
    TogglePause,  // toggle-pause: pause or resume
    Stop,         // stop: the neutral stance, then the runtime ends
  };
  Kind kind = Kind::Stop;
  std::string module;
  double value = 0;
};

/// Parses one command (words separated by spaces; case matters). Throws std::invalid_argument
/// saying what was expected.
RuntimeCommand parse_runtime_command(const std::string& text);

/// The command language, one command per line, for `locomod run --help` and the `help` key.
const char* runtime_command_help();

}  // namespace locomod::deploy
