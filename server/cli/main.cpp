// The locomod command line: one executable, one subcommand per task.
#include <cstdio>
#include <exception>

#include "server/cli/commands.h"
#include "server/plugin_checks/plugin_isolation.h"

int main(int argc, char** argv) {
  locomod::install_default_plugin_checks(locomod::isolated_plugin_checks());  // before any thread
  CLI::App app{"locomod: learn and run modular CPG-RBF locomotion controllers in Bullet"};
  app.require_subcommand(1);
  app.set_version_flag("--version", LOCOMOD_VERSION);
  locomod::cli::register_home(app);
  locomod::cli::register_plugins(app);
  locomod::cli::register_rollout(app);
  locomod::cli::register_bench(app);
  locomod::cli::register_train(app);
  locomod::cli::register_campaign(app);
  locomod::cli::register_eval(app);
  locomod::cli::register_view(app);
  locomod::cli::register_serve(app);
  locomod::cli::register_worker(app);
  locomod::cli::register_robot(app);
  locomod::cli::register_client(app);
  locomod::cli::register_run(app);
  locomod::cli::register_sim_robot(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "locomod: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
