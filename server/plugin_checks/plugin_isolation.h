// The load checks the locomod executable gives every plugin registry.
#pragma once

#include "core/plugin_checks.h"

namespace locomod {

/// Each behaviour's code probed in a child process (run_probe_in_child), each scene file loaded
/// as a scene for the default robot (sim::load_scene), its error the problem.
PluginChecks isolated_plugin_checks();

}  // namespace locomod
