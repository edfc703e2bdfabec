#include "server/deploy/learned_on.h"

#include <stdexcept>

namespace locomod::deploy {

std::vector<std::string> sets_of_other_robots(const ControllerSpec& spec, const std::string& robot) {
  std::vector<std::string> out;
  const auto check = [&](const WeightSet& w, const std::string& file) {
    if (!w.robot.empty() && w.robot != robot) out.push_back(file + " (" + w.behaviour + ", learned on '" + w.robot + "')");
  };
  check(spec.base, spec.path);
  for (const ControllerModuleSpec& m : spec.modules) check(m.weights, m.path);
  return out;
}

void require_learned_on(const ControllerSpec& spec, const std::string& robot, bool allow_other_robot) {
  const std::vector<std::string> other = sets_of_other_robots(spec, robot);
  if (other.empty() || allow_other_robot) return;
  std::string list;
  for (const std::string& s : other) list += (list.empty() ? "" : "; ") + s;
  throw std::runtime_error("refusing to run on robot '" + robot + "' weight sets learned on another robot: " + list +
                           " (its joints mean something else here; --allow-other-robot runs it anyway)");
}

}  // namespace locomod::deploy
