#include "core/plugin_checks.h"

namespace locomod {

namespace {

PluginChecks& installed() {
  static PluginChecks checks;
  return checks;
}

}  // namespace

const PluginChecks& default_plugin_checks() { return installed(); }

void install_default_plugin_checks(PluginChecks checks) { installed() = std::move(checks); }

}  // namespace locomod
