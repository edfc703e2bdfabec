// Finding the files a behaviour's manifest names: beside the manifest first (a behaviour folder
// is a package, as Gazebo finds model:// resources beside the model), then in the tree.
#pragma once

#include <string>

#include "core/behaviour.h"
#include "core/plugin_checks.h"

namespace locomod {

/// Resolves and checks the files `b`'s manifest names, which lives in `folder`: its training
/// scene (`<folder>/<scene>` when that exists, made a path; else a name under
/// <LOCOMOD_HOME>/environments/, kept as written) and its evaluation plans (`<folder>/<plan>`,
/// else <LOCOMOD_HOME>/<plan>; each a "locomod.eval" file). A scene is checked with
/// `checks.scene_problem`. Throws std::runtime_error naming the manifest, the field and the
/// folder searched.
void resolve_package_files(Behaviour& b, const std::string& folder, const PluginChecks& checks);

}  // namespace locomod
