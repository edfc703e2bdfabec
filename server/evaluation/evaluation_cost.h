// What an evaluation plan costs (rollouts, simulated seconds, recording bytes), worked out from
// its JSON by arithmetic alone, and the limits it is checked against before anything is built
// (docs/evaluation.md, "Limits").
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace locomod {

/// The most one evaluation may cost; `locomod eval`, `locomod campaign` and `locomod serve` take
/// these defaults and their --max-eval-* flags override them.
struct EvalLimits {
  double rollouts = 100000;
  double sim_seconds = 1e6;             // simulated seconds, summed over the rollouts
  double recording_bytes = 256e6;       // what the recorded rollouts store, all copies together
};

/// An upper bound of what a plan would do. Doubles: a product of sweep sizes never overflows.
struct EvalCost {
  double rollouts = 0, sim_seconds = 0, recording_bytes = 0;
};

/// About what one recorded rollout stores per simulated second in each of its copies (the
/// eval_rollouts row, recordings/<stem>.json, and the replay page that embeds it), and what its
/// replay page adds once (three.js and uPlot inline): measured on MORF, 112 kB per second and
/// 2.97 MB, with margin; a test holds a real recording under it.
constexpr double kRecordingBytesPerSecond = 150e3;
constexpr double kRecordingCopies = 3;
constexpr double kReplayPageBytes = 4e6;

/// What one recorded rollout of `seconds` simulated seconds stores, by the constants above.
double recording_bytes(double seconds);

/// The plan's cost: for each case, controllers (1, 2 with a baseline) x seeds x the product of
/// its sweep sizes rollouts, each of its "seconds" (default 6), and the recorded ones'
/// recording_bytes(). Reads only counts and numbers; a field of the wrong shape counts as one
/// (the parser refuses it afterwards). Linear in the size of the JSON.
EvalCost eval_plan_cost(const nlohmann::json& plan);

/// "field 'cases[2]': 1 controller x 3136 sweep points x 5000 seeds = 15680000 rollouts, at most
/// 100000 (--max-eval-rollouts)" when the plan's cost passes a limit, else nothing. The field is
/// the case that alone passes it, else "cases"; `field_prefix` goes before it ("steps[3].eval.").
std::optional<std::string> eval_cost_problem(const nlohmann::json& plan, const EvalLimits& limits,
                                             const std::string& field_prefix = "");
/// The same for `plan` with the fields of `with` put in its place (a campaign step's "with"),
/// without copying either.
std::optional<std::string> eval_cost_problem(const nlohmann::json& plan, const nlohmann::json& with,
                                             const EvalLimits& limits, const std::string& field_prefix);
/// Throws std::runtime_error "<origin>: " + eval_cost_problem() when there is one.
void check_eval_cost(const nlohmann::json& plan, const std::string& origin, const EvalLimits& limits);

}  // namespace locomod
