// Running a plugin's load check in a child process, so that a crash in its code is reported,
// not shared.
#pragma once

#include <chrono>
#include <string>

#include "core/plugin_checks.h"

namespace locomod {

/// Runs `probe` in a forked child and returns the problems it found. A child that dies of a
/// signal, exits without reporting, or is still running after `deadline` (then killed) gives
/// one problem naming `library` and what happened ("... crashed with SIGSEGV (Segmentation
/// fault) in lib.so"). The child inherits the libraries already loaded and only writes its
/// problems to a pipe.
std::vector<std::string> run_probe_in_child(const std::string& library, const PluginChecks::Probe& probe,
                                            std::chrono::milliseconds deadline = std::chrono::seconds(20));

}  // namespace locomod
