// The behaviours the Python module's calls share: loaded once per process, on first use.
#pragma once

#include <memory>

#include "core/plugin_registry.h"

namespace locomod::python {

/// The default plugin folders' behaviours (plugin_home(), then LOCOMOD_PLUGIN_PATH as it was on
/// first use).
const std::shared_ptr<const PluginRegistry>& shared_plugins();

}  // namespace locomod::python
