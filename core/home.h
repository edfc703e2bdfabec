// Where locomod's data folders (robots/, environments/, weights/) are found.
#pragma once

#include <string>

namespace locomod {

/// LOCOMOD_HOME when set, else the source tree this binary was built from.
std::string locomod_home();

/// `name_or_path` itself when it names an existing file or contains a '/', else
/// <home>/<folder>/<name_or_path>[.json]: lets commands take "obstacle" for
/// environments/obstacle.json.
std::string resolve_data_file(const std::string& name_or_path, const std::string& folder);

}  // namespace locomod
