// Reading a behaviour's manifest.json, the data half of a behaviour plugin.
#pragma once

#include <string>

#include "core/behaviour.h"

namespace locomod {

/// True for the names behaviours, parameters and terms may have: letters, digits, '_' and '-',
/// at most 64 (they end up in job files, URLs and folder names).
bool valid_behaviour_name(const std::string& name);

/// Reads `path` ({"format": "locomod.behaviour", "version": 1, ...}, see docs/plugins.md).
/// Checks its shape and names (kind, filter, unique and finite parameters, unique terms, each
/// term a formula or code) but not what its formulas mean; the registry does that. Throws
/// std::runtime_error naming the file and the field. The result has no code attached, and its
/// scene and plans are as written (core/plugin_package.h resolves them).
Behaviour read_manifest(const std::string& path);

}  // namespace locomod
