// Where locomod's data folders (robots/, environments/, weights/) are found.
#pragma once

#include <string>
#include <vector>

namespace locomod {

/// LOCOMOD_HOME when set, else the source tree this binary was built from.
std::string locomod_home();

/// `message` with every "<folder>/" (as given and with links resolved) removed, so that what a
/// server answers names files as its tree does, not where this machine keeps that tree.
std::string without_folder(std::string message, const std::string& folder);

/// `name_or_path` itself when it names an existing file or contains a '/', else
/// <home>/<folder>/<name_or_path>[.json]: lets commands take "obstacle" for
/// environments/obstacle.json.
std::string resolve_data_file(const std::string& name_or_path, const std::string& folder);

/// Where a path written in a job, plan or other input file points: itself when absolute, else
/// the first folder/path that exists, in the order given (lexically normalised). Returns ""
/// when there is none. `want_folder` looks for a folder instead of a regular file.
std::string find_in_folders(const std::string& path, const std::vector<std::string>& folders,
                            bool want_folder = false);

}  // namespace locomod
