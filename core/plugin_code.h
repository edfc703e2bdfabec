// A plugin library's callbacks as the host calls them, whichever ABI the library was built for.
#pragma once

#include <cstdint>
#include <string>

#include "core/plugin_api.h"

namespace locomod {

/// ABI 4's filter_reset, which returned nothing and so could not refuse a robot.
using Abi4FilterReset = void (*)(void* state, const LocomodParams* params, const LocomodRobot* robot);

/// The code of one behaviour: a current descriptor with every field past the plugin's
/// struct_size read as zero (a plugin built before a callback existed has none), or an ABI 4
/// descriptor translated, its reset kept apart because it returns nothing. The callbacks point
/// into the library, which must outlive this.
class PluginCode {
 public:
  /// A descriptor of the current ABI: min(struct_size, sizeof) bytes of it, the rest zero.
  static PluginCode from_descriptor(const LocomodPlugin& descriptor);
  /// The fields of an ABI 4 descriptor.
  static PluginCode from_abi4(const char* name, uint32_t filter_state_size, Abi4FilterReset filter_reset,
                              decltype(LocomodPlugin::filter_step) filter_step,
                              decltype(LocomodPlugin::reward_term) reward_term);

  /// The callbacks as the current ABI lays them out (filter_reset NULL for ABI 4: use reset()).
  const LocomodPlugin& abi() const { return abi_; }
  /// The ABI the library was built for.
  uint32_t abi_version() const { return abi_.abi_version; }
  bool has_filter_reset() const { return abi_.filter_reset || abi4_reset_; }
  /// Runs the library's filter_reset on `state`; returns "" when it takes the robot, else the
  /// reason it gave for refusing it (never empty). Nothing happens without a filter_reset.
  std::string reset(void* state, const LocomodParams* params, const LocomodRobot* robot) const;

 private:
  LocomodPlugin abi_{};
  Abi4FilterReset abi4_reset_ = nullptr;
};

}  // namespace locomod
