// All behaviour plugins found in the plugin folders, loaded once and kept open.
#pragma once

#include <string>
#include <vector>

#include "core/plugin_loader.h"

namespace locomod {

/// The plugins that loaded, by unique name, plus a diagnostic for every library that did not.
/// A bad library never stops the others from loading. Move-only: the descriptors point into
/// libraries that stay open for the registry's life.
class PluginRegistry {
 public:
  /// The build's plugin folder (LOCOMOD_BUILD_PLUGIN_DIR), then each folder of the
  /// colon-separated LOCOMOD_PLUGIN_PATH environment variable.
  static PluginRegistry load_default();
  /// Every lib*.so of each folder, folders in the given order, files sorted by name; for a
  /// duplicate name the first library found wins.
  static PluginRegistry load_from(const std::vector<std::string>& folders);
  /// The folders load_default() searches.
  static std::vector<std::string> default_folders();

  /// The plugin called `name`, or nullptr.
  const LocomodPlugin* find(const std::string& name) const;
  /// The plugin called `name`; throws std::invalid_argument naming the known plugins.
  const LocomodPlugin& get(const std::string& name) const;
  /// The library file `name` was loaded from; throws like get().
  const std::string& file_of(const std::string& name) const;

  const std::vector<PluginLibrary>& plugins() const { return plugins_; }
  /// The folders searched, in order.
  const std::vector<std::string>& folders() const { return folders_; }
  /// One line per library or folder that could not be used, each naming the file.
  const std::vector<std::string>& diagnostics() const { return diagnostics_; }
  /// Names of the loaded plugins, comma-separated, for error messages.
  std::string known_names() const;

 private:
  void load_folder(const std::string& folder);
  void add(const std::string& file);
  const PluginLibrary& library(const std::string& name) const;

  std::vector<std::string> folders_;
  std::vector<PluginLibrary> plugins_;
  std::vector<std::string> diagnostics_;
  std::vector<std::string> seen_files_;
};

}  // namespace locomod
