// Subcommands of the locomod executable. Each lives in its own file and registers itself here;
// main.cpp only composes them.
#pragma once

#include <CLI/CLI.hpp>

namespace locomod::cli {

void register_home(CLI::App& app);     // where data and plugins are found
void register_plugins(CLI::App& app);
void register_rollout(CLI::App& app);
void register_bench(CLI::App& app);
void register_train(CLI::App& app);
void register_campaign(CLI::App& app);
void register_eval(CLI::App& app);
void register_view(CLI::App& app);
void register_serve(CLI::App& app);
void register_worker(CLI::App& app);
void register_robot(CLI::App& app);   // robot check
void register_client(CLI::App& app);  // submit, jobs, evals, status, cancel, weights, delete
void register_run(CLI::App& app);        // run a controller on a robot
void register_sim_robot(CLI::App& app);  // the simulator as a robot

}  // namespace locomod::cli
