// The --max-eval-* options of `locomod eval`, `locomod campaign` and `locomod serve`: one set of
// names, defaults and bounds for what one evaluation may cost (docs/evaluation.md, "Limits").
#pragma once

#include <CLI/CLI.hpp>

#include "server/evaluation/evaluation_cost.h"

namespace locomod::cli {

/// Adds --max-eval-rollouts, --max-eval-sim-seconds and --max-recording-bytes to `cmd`, each
/// defaulting to what `limits` holds and writing into it.
void add_eval_limit_options(CLI::App* cmd, EvalLimits& limits);

}  // namespace locomod::cli
