// A controller file: which weight sets make up a modular controller.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace locomod {

/// One behaviour module of a controller file; advanced modules carry an activation schedule.
struct ModuleEntry {
  std::string weights_path;
  std::string behaviour;  // from the weight file when read_controller_file loads it
  std::vector<std::pair<double, double>> active_intervals_s;  // empty = always active
};

/// A controller = base weight set + modules (+ activation schedule of advanced ones).
struct ControllerFile {
  std::string base_path;
  std::vector<ModuleEntry> modules;
};

/// Reads {"format": "locomod.controller", "version": 1, "base": ..., "modules": [...]}.
/// Relative paths are resolved against the file's folder. Throws std::runtime_error naming
/// the file and the field.
ControllerFile read_controller_file(const std::string& path);

}  // namespace locomod
