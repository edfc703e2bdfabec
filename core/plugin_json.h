// Behaviours described as JSON, for `locomod plugins --json` and the server's GET /plugins.
#pragma once

#include <nlohmann/json.hpp>

#include "core/plugin_registry.h"

namespace locomod {

/// Everything a user needs to write a job for `behaviour`: name, kind, description, training
/// defaults, inhibited modules, filter, parameters with defaults and docs, reward terms with
/// their formulas, and the files it came from.
nlohmann::json describe_plugin(const Behaviour& behaviour);

/// {"folders": [...], "plugins": [describe_plugin...], "common_quantities": {...},
/// "diagnostics": [...]}.
nlohmann::json describe_registry(const PluginRegistry& registry);

}  // namespace locomod
