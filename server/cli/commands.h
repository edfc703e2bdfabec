// Subcommands of the locomod executable. Each lives in its own file and registers itself here;
// main.cpp only composes them.
#pragma once

#include <CLI/CLI.hpp>

namespace locomod::cli {

void register_plugins(CLI::App& app);
void register_train(CLI::App& app);

}  // namespace locomod::cli
