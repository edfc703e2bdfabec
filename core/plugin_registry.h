// Every behaviour plugin found in the plugin folders, loaded once and kept open.
#pragma once

#include <string>
#include <vector>

#include "core/behaviour.h"
#include "core/plugin_checks.h"
#include "core/plugin_loader.h"

namespace locomod {

/// The behaviours that loaded, by unique name, plus a diagnostic for every one that did not. A
/// behaviour is a folder holding manifest.json and, where the manifest asks for code,
/// lib<name>.so. A bad behaviour never stops the others from loading, and with an isolating
/// PluginChecks not even one whose code crashes. Move-only: behaviours point into libraries
/// that stay open for the registry's life.
class PluginRegistry {
 public:
  /// The shipped behaviours (plugin_home(): the build's plugin folder, or the installed one),
  /// then each folder of the colon-separated LOCOMOD_PLUGIN_PATH environment variable.
  /// Checks them with default_plugin_checks().
  static PluginRegistry load_default();
  /// Each folder in the given order: the behaviour it is (it holds manifest.json), or the
  /// behaviours of its sub-folders, sorted by name; for a duplicate name the first one wins.
  static PluginRegistry load_from(const std::vector<std::string>& folders,
                                  const PluginChecks& checks = default_plugin_checks());
  /// The folders load_default() searches.
  static std::vector<std::string> default_folders();

  /// The behaviour called `name` (or, failing that, with `name` among its aliases), or nullptr.
  const Behaviour* find(const std::string& name) const;
  /// The behaviour called `name`; throws std::invalid_argument with why_missing(name).
  const Behaviour& get(const std::string& name) const;
  /// Why find(name) finds nothing: the diagnostic of a behaviour of that name (or folder) that
  /// failed to load, else "unknown behaviour 'name' (loaded: ...)".
  std::string why_missing(const std::string& name) const;

  const std::vector<Behaviour>& behaviours() const { return behaviours_; }
  /// The folders searched, in order.
  const std::vector<std::string>& folders() const { return folders_; }
  /// One line per behaviour or folder that could not be used, each naming the file.
  const std::vector<std::string>& diagnostics() const { return diagnostics_; }
  /// Names of the loaded behaviours, comma-separated, for error messages.
  std::string known_names() const;

 private:
  void load_folder(const std::string& folder, const PluginChecks& checks);
  void add(const std::string& folder, const PluginChecks& checks);
  Behaviour load(const std::string& folder, const PluginChecks& checks, std::string& name);

  std::vector<std::string> folders_;
  std::vector<PluginLibrary> libraries_;
  std::vector<Behaviour> behaviours_;
  std::vector<std::string> diagnostics_;
  std::vector<std::pair<std::string, std::string>> failed_;  // (behaviour or folder name, diagnostic)
  std::vector<std::string> seen_folders_;
};

}  // namespace locomod
