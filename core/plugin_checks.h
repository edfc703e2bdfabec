// What the layers above core add to a behaviour's load checks: core can neither own processes nor
// read scenes, so the executable hands it a way to run a probe where a crash is caught and a way
// to check a scene file.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace locomod {

/// The hooks a PluginRegistry calls while checking a behaviour. The defaults run the probe in
/// this process (a crash in plugin code then ends it) and take any existing scene file.
struct PluginChecks {
  /// A check that calls a behaviour's code (its filter_reset and reward_term on a probe robot)
  /// and returns the problems it found.
  using Probe = std::function<std::vector<std::string>()>;
  /// Runs `probe` for the library file `library` and returns its problems; an isolating runner
  /// returns a crash as one problem (signal, library) instead of dying with it.
  std::function<std::vector<std::string>(const std::string& library, const Probe& probe)> run_probe =
      [](const std::string&, const Probe& probe) { return probe(); };
  /// What is wrong with the scene file `path` (it exists), or "" when it loads.
  std::function<std::string(const std::string& path)> scene_problem = [](const std::string&) { return ""; };
};

/// The checks PluginRegistry::load_default() uses: the defaults until an executable installs
/// others.
const PluginChecks& default_plugin_checks();
/// Makes `checks` the default. Call once at startup, before any thread loads plugins.
void install_default_plugin_checks(PluginChecks checks);

}  // namespace locomod
