#include "core/plugin_code.h"

#include <algorithm>
#include <cstring>

namespace locomod {

PluginCode PluginCode::from_descriptor(const LocomodPlugin& descriptor) {
  PluginCode code;
  std::memcpy(&code.abi_, &descriptor, std::min<size_t>(descriptor.struct_size, sizeof(LocomodPlugin)));
  code.abi_.struct_size = static_cast<uint32_t>(sizeof(LocomodPlugin));
  return code;
}

PluginCode PluginCode::from_abi4(const char* name, uint32_t filter_state_size, Abi4FilterReset filter_reset,
                                 decltype(LocomodPlugin::filter_step) filter_step,
                                 decltype(LocomodPlugin::reward_term) reward_term) {
  PluginCode code;
  code.abi_.abi_version = 4;
  code.abi_.struct_size = static_cast<uint32_t>(sizeof(LocomodPlugin));
  code.abi_.name = name;
  code.abi_.filter_state_size = filter_state_size;
  code.abi_.filter_step = filter_step;
  code.abi_.reward_term = reward_term;
  code.abi4_reset_ = filter_reset;
  return code;
}

std::string PluginCode::reset(void* state, const LocomodParams* params, const LocomodRobot* robot) const {
  if (abi4_reset_) {
    abi4_reset_(state, params, robot);
    return "";
  }
  if (!abi_.filter_reset) return "";
  char text[256] = {};
  LocomodMessage refusal{text, sizeof text};
  if (abi_.filter_reset(state, params, robot, &refusal) == 0) return "";
  text[sizeof text - 1] = '\0';  // a plugin that wrote past its terminator is still read safely
  return text[0] ? text : "refused without a reason";
}

}  // namespace locomod
