// Where locomod's data folders (robots/, environments/, weights/, jobs/) and plugins are found.
#pragma once

#include <string>
#include <vector>

namespace locomod {

/// LOCOMOD_HOME when set; else, installed, <prefix>/share/locomod; else the source tree this
/// binary was built from. The last place data is looked for (see data_search_path()).
std::string locomod_home();

/// Where the shipped behaviours are: <prefix>/lib/locomod/plugins installed, else the build's
/// plugin folder.
std::string plugin_home();

/// The install prefix this code runs from (the folder above bin/ or lib/ that holds
/// share/locomod), or "" when it runs from a build tree.
std::string install_prefix();

/// The folders a bare data name is looked for in, first match wins: the current folder, each
/// entry of LOCOMOD_PATH (':'-separated), $XDG_DATA_HOME/locomod (~/.local/share/locomod), then
/// locomod_home(). Users keep their own robots/, environments/, jobs/ and weights/ before the
/// shipped ones.
std::vector<std::string> data_search_path();

/// Where a relative path written in an input file (a job, plan or campaign) is looked for: the
/// file's own folder, then data_search_path().
std::vector<std::string> input_folders(const std::string& file_folder);

/// `message` with every "<folder>/" (as given and with links resolved) removed, so that what a
/// server answers names files as its tree does, not where this machine keeps that tree.
std::string without_folder(std::string message, const std::string& folder);

/// `name_or_path` itself when it names an existing file or contains a '/', else the first
/// <root>/<folder>/<name_or_path>[.json] over data_search_path() (the one under locomod_home()
/// when none exists): lets commands take "obstacle" for environments/obstacle.json.
std::string resolve_data_file(const std::string& name_or_path, const std::string& folder);

/// Where a path written in a job, plan or other input file points: itself when absolute, else
/// the first folder/path that exists, in the order given (lexically normalised). Returns ""
/// when there is none. `want_folder` looks for a folder instead of a regular file.
std::string find_in_folders(const std::string& path, const std::vector<std::string>& folders,
                            bool want_folder = false);

}  // namespace locomod
