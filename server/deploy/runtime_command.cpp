#include "server/deploy/runtime_command.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/text_number.h"

namespace locomod::deploy {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

double number(const std::string& text, const std::string& command) {
  const std::optional<double> v = text_number(text);
  if (!v) throw std::invalid_argument("command '" + command + "': '" + text + "' is not a number");
  return *v;
}

}  // namespace

RuntimeCommand parse_runtime_command(const std::string& text) {
  const std::vector<std::string> w = words(text);
  if (w.empty()) throw std::invalid_argument("empty command (try 'help')");
  using K = RuntimeCommand::Kind;
  RuntimeCommand c;
  const std::string& verb = w[0];
  auto arity = [&](size_t lo, size_t hi) {
    if (w.size() - 1 < lo || w.size() - 1 > hi)
      throw std::invalid_argument("command '" + text + "': expected " +
                                  (lo == hi ? std::to_string(lo) : std::to_string(lo) + " or " + std::to_string(hi)) +
                                  " argument" + (hi == 1 ? "" : "s") + " after '" + verb + "'");
  };
  static const std::vector<std::pair<const char*, K>> module_verbs = {
      {"enable", K::Enable}, {"disable", K::Disable},   {"toggle", K::Toggle},        {"remove", K::Remove},
      {"add", K::Add},       {"activate", K::Activate}, {"deactivate", K::Deactivate}};
  for (const auto& [name, kind] : module_verbs) {
    if (verb != name) continue;
    arity(1, kind == K::Activate ? 2 : 1);
    c.kind = kind;
    c.module = w[1];
    c.value = kind == K::Activate ? (w.size() == 3 ? number(w[2], text) : 1.0) : 0.0;
    return c;
  }
  static const std::vector<std::pair<const char*, K>> plain = {
      {"pause", K::Pause}, {"resume", K::Resume}, {"toggle-pause", K::TogglePause}, {"stop", K::Stop}};
  for (const auto& [name, kind] : plain) {
    if (verb != name) continue;
    arity(0, 0);
    c.kind = kind;
    return c;
  }
  if (verb == "heading" || verb == "turn") {
    arity(1, 1);
    if (verb == "heading" && (w[1] == "off" || w[1] == "follow")) {
      c.kind = w[1] == "off" ? K::HeadingOff : K::HeadingFollow;
      return c;
    }
    c.kind = verb == "heading" ? K::Heading : K::Turn;
    c.value = number(w[1], text) * kDeg;
    return c;
  }
  throw std::invalid_argument("unknown command '" + text + "' (try 'help')");
}

const char* runtime_command_help() {
  return "enable M | disable M | toggle M     a module contributes, or not (its filter keeps running)\n"
         "remove M | add M                    a module out of the network (a sensor fault), or back in\n"
         "activate M [VALUE] | deactivate M   an advanced module's high-level command (default 1)\n"
         "heading DEG | turn DEG | heading off  the operator's heading: world yaw, DEG left of now, none\n"
         "heading follow                      follow the heading topic again (an operator's heading overrides it)\n"
         "pause | resume | toggle-pause       the neutral stance with the controller frozen, or walk on\n"
         "stop                                the neutral stance, then the runtime ends\n";
}

}  // namespace locomod::deploy
