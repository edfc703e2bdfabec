#include "core/robot_layout.h"

#include <cmath>
#include <stdexcept>

#include "core/types.h"

namespace locomod {

int RobotLayout::weights_per_set() const { return kKernels * joints_per_leg(); }

void RobotLayout::check() const {
  const std::string who = "robot '" + robot + "'";
  if (legs.empty() || legs.size() > LOCOMOD_MAX_LEGS)
    throw std::invalid_argument(who + ": " + std::to_string(legs.size()) + " legs, expected 1 to " +
                                std::to_string(LOCOMOD_MAX_LEGS));
  if (joint_groups.empty()) throw std::invalid_argument(who + ": a leg has no joints");
  for (const LegLayout& leg : legs) {
    if (!(leg.tags.phase >= 0 && leg.tags.phase < 1))
      throw std::invalid_argument(who + ": leg '" + leg.name + "': phase must be in [0, 1)");
    if (leg.tags.side != 1 && leg.tags.side != -1)
      throw std::invalid_argument(who + ": leg '" + leg.name + "': side must be +1 (left) or -1 (right)");
  }
}

RobotView::RobotView(const RobotLayout& layout) : name_(layout.robot) {
  for (const LegLayout& leg : layout.legs) legs_.push_back(leg.tags);
  robot_.leg_count = static_cast<uint32_t>(legs_.size());
  robot_.legs = legs_.data();
  robot_.walk_height_m = layout.walk_height_m;
  robot_.width_m = layout.width_m;
  robot_.height_m = layout.height_m;
  robot_.leg_length_m = layout.leg_length_m;
}

}  // namespace locomod
