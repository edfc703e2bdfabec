// A drawing of a robot in its neutral stance, from above and from the side, as SVG text: the
// body, each leg's chain labelled with its name, tags and phase, the feet, the IMU and the optic
// ray. People check a mapping faster by looking than by reading (`robot check --picture`).
#pragma once

#include <string>

#include "sim/robot_model.h"

namespace locomod::sim {

/// The SVG document of `robot`'s stance.
std::string stance_picture(const RobotModel& robot);

}  // namespace locomod::sim
