// Every behaviour plugin found in the plugin folders, loaded once and kept open.
#pragma once

#include <string>
#include <vector>

#include "core/behaviour.h"
#include "core/plugin_loader.h"

namespace locomod {

/// The behaviours that loaded, by unique name, plus a diagnostic for every one that did not. A
/// behaviour is a folder holding manifest.json and, where the manifest asks for code,
/// lib<name>.so. A bad behaviour never stops the others from loading. Move-only: behaviours
/// point into libraries that stay open for the registry's life.
class PluginRegistry {
 public:
  /// The shipped behaviours (plugin_home(): the build's plugin folder, or the installed one),
  /// then each folder of the colon-separated LOCOMOD_PLUGIN_PATH environment variable.
  static PluginRegistry load_default();
  /// Each folder in the given order: the behaviour it is (it holds manifest.json), or the
  /// behaviours of its sub-folders, sorted by name; for a duplicate name the first one wins.
  static PluginRegistry load_from(const std::vector<std::string>& folders);
  /// The folders load_default() searches.
  static std::vector<std::string> default_folders();

  /// The behaviour called `name` (or, failing that, with `name` among its aliases), or nullptr.
  const Behaviour* find(const std::string& name) const;
  /// The behaviour called `name`; throws std::invalid_argument naming the known ones.
  const Behaviour& get(const std::string& name) const;

  const std::vector<Behaviour>& behaviours() const { return behaviours_; }
  /// The folders searched, in order.
  const std::vector<std::string>& folders() const { return folders_; }
  /// One line per behaviour or folder that could not be used, each naming the file.
  const std::vector<std::string>& diagnostics() const { return diagnostics_; }
  /// Names of the loaded behaviours, comma-separated, for error messages.
  std::string known_names() const;

 private:
  void load_folder(const std::string& folder);
  void add(const std::string& folder);
  Behaviour load(const std::string& folder);

  std::vector<std::string> folders_;
  std::vector<PluginLibrary> libraries_;
  std::vector<Behaviour> behaviours_;
  std::vector<std::string> diagnostics_;
  std::vector<std::string> seen_folders_;
};

}  // namespace locomod
