// Plugins described as JSON, for `locomod plugins --json` and the server's GET /plugins.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.h"

namespace locomod {

/// Everything a user needs to write a job for `plugin`: name, kind, description, training
/// defaults, inhibited modules (a list), parameters with defaults and docs, reward terms.
nlohmann::json describe_plugin(const LocomodPlugin& plugin);

/// {"folders": [...], "plugins": [describe_plugin + "file"], "diagnostics": [...]}.
nlohmann::json describe_registry(const PluginRegistry& registry);

}  // namespace locomod
