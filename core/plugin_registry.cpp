#include "core/plugin_registry.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace locomod {

namespace fs = std::filesystem;

namespace {

bool is_plugin_file(const fs::directory_entry& entry) {
  const std::string name = entry.path().filename().string();
  return entry.is_regular_file() && name.rfind("lib", 0) == 0 && name.size() > 6 &&
         name.compare(name.size() - 3, 3, ".so") == 0;
}

}  // namespace

std::vector<std::string> PluginRegistry::default_folders() {
  std::vector<std::string> folders{LOCOMOD_BUILD_PLUGIN_DIR};
  if (const char* path = std::getenv("LOCOMOD_PLUGIN_PATH")) {
    std::stringstream list(path);
    std::string folder;
    while (std::getline(list, folder, ':')) {
      if (!folder.empty()) folders.push_back(folder);
    }
  }
  return folders;
}

PluginRegistry PluginRegistry::load_default() { return load_from(default_folders()); }

PluginRegistry PluginRegistry::load_from(const std::vector<std::string>& folders) {
  PluginRegistry registry;
  registry.folders_ = folders;
  for (const std::string& folder : folders) registry.load_folder(folder);
  return registry;
}

void PluginRegistry::load_folder(const std::string& folder) {
  std::error_code error;
  fs::directory_iterator it(folder, error);
  if (error) {
    diagnostics_.push_back(folder + ": plugin folder not readable: " + error.message());
    return;
  }
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : it) {
    if (is_plugin_file(entry)) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  for (const std::string& file : files) add(file);
}

void PluginRegistry::add(const std::string& file) {
  // The same folder may be listed twice (build folder also on LOCOMOD_PLUGIN_PATH): not a clash.
  std::error_code error;
  const std::string canonical = fs::weakly_canonical(file, error).string();
  const std::string key = error ? file : canonical;
  if (std::find(seen_files_.begin(), seen_files_.end(), key) != seen_files_.end()) return;
  seen_files_.push_back(key);
  try {
    PluginLibrary library = PluginLibrary::open(file);
    const std::string name = library.descriptor().name;
    if (find(name) != nullptr) {
      diagnostics_.push_back(file + ": duplicate plugin name '" + name + "', already loaded from " +
                             file_of(name) + "; ignored");
      return;
    }
    plugins_.push_back(std::move(library));
  } catch (const PluginLoadError& e) {
    diagnostics_.push_back(e.what());
  }
}

const PluginLibrary& PluginRegistry::library(const std::string& name) const {
  for (const PluginLibrary& library : plugins_) {
    if (name == library.descriptor().name) return library;
  }
  throw std::invalid_argument("unknown behaviour plugin '" + name + "' (loaded: " + known_names() +
                              ")");
}

const LocomodPlugin* PluginRegistry::find(const std::string& name) const {
  for (const PluginLibrary& library : plugins_) {
    if (name == library.descriptor().name) return &library.descriptor();
  }
  return nullptr;
}

const LocomodPlugin& PluginRegistry::get(const std::string& name) const {
  return library(name).descriptor();
}

const std::string& PluginRegistry::file_of(const std::string& name) const {
  return library(name).file();
}

std::string PluginRegistry::known_names() const {
  std::string names;
  for (const PluginLibrary& library : plugins_) {
    if (!names.empty()) names += ", ";
    names += library.descriptor().name;
  }
  return names.empty() ? "none" : names;
}

}  // namespace locomod
