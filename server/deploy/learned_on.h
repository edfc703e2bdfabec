// Which robot a controller's weight sets were learned on: a deployment refuses a controller of
// another robot (its joints' meaning differs even where the layout fits) unless asked to run it.
#pragma once

#include <string>
#include <vector>

#include "sim/controller_assembly.h"

namespace locomod::deploy {

/// "weights/quad/base.json (base, learned on 'quad')" for every set of `spec` learned on a robot
/// other than `robot`; sets that do not say where they were learned are not listed.
std::vector<std::string> sets_of_other_robots(const ControllerSpec& spec, const std::string& robot);

/// Throws std::runtime_error naming the files when a set was learned on another robot, unless
/// `allow_other_robot` (the operator's --allow-other-robot).
void require_learned_on(const ControllerSpec& spec, const std::string& robot, bool allow_other_robot);

}  // namespace locomod::deploy
