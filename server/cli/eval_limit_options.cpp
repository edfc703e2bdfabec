#include "server/cli/eval_limit_options.h"

#include "server/cli/option_checks.h"

namespace locomod::cli {

void add_eval_limit_options(CLI::App* cmd, EvalLimits& limits) {
  cmd->add_option("--max-eval-rollouts", limits.rollouts,
                  "Most rollouts one evaluation may have (controllers x seeds x sweep points, summed over cases)")
      ->check(finite_in(1, 1e12))
      ->capture_default_str();
  cmd->add_option("--max-eval-sim-seconds", limits.sim_seconds,
                  "Most simulated seconds one evaluation may run, summed over its rollouts")
      ->check(finite_in(1, 1e15))
      ->capture_default_str();
  cmd->add_option("--max-recording-bytes", limits.recording_bytes,
                  "Most bytes one evaluation's recorded rollouts may store (estimated up front; the writer stops there)")
      ->check(finite_in(0, 1e15))
      ->capture_default_str();
}

}  // namespace locomod::cli
