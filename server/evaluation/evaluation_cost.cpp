#include "server/evaluation/evaluation_cost.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "sim/start_phases.h"

namespace locomod {

namespace {

constexpr double kDefaultSeconds = 6;  // EvalCase's

/// What one case costs, with the factors a message shows.
struct CaseCost {
  double controllers = 1, seeds = 1, points = 1, recorded = 0, seconds = kDefaultSeconds;
  EvalCost cost;
};

double count_of(const nlohmann::json& v) { return v.is_array() ? double(v.size()) : 1; }

double seed_count(const nlohmann::json& c) {
  const nlohmann::json* seeds = c.contains("seeds") ? &c["seeds"] : nullptr;
  if (!seeds) return 1;
  if (seeds->is_array()) return double(seeds->size());
  if (seeds->is_object() && seeds->contains("every_start_phase")) return sim::kStartPhases;
  if (seeds->is_object() && seeds->contains("count") && (*seeds)["count"].is_number()) {
    const double n = (*seeds)["count"].get<double>();
    return std::isfinite(n) && n >= 1 ? n : 1;
  }
  return 1;
}

CaseCost case_cost(const nlohmann::json& c, double controllers) {
  CaseCost k;
  k.controllers = controllers;
  if (c.is_object()) {
    k.seeds = seed_count(c);
    if (c.contains("set") && c["set"].is_object())
      for (const auto& [name, values] : c["set"].items()) k.points *= std::max(1.0, count_of(values));
    if (c.contains("record") && c["record"].is_array()) k.recorded = double(c["record"].size());
    if (c.contains("seconds") && c["seconds"].is_number()) {
      const double s = c["seconds"].get<double>();
      if (std::isfinite(s) && s > 0) k.seconds = s;
    }
  }
  k.cost.rollouts = k.controllers * k.seeds * k.points;
  k.cost.sim_seconds = k.cost.rollouts * k.seconds;
  k.cost.recording_bytes = k.controllers * k.points * k.recorded * recording_bytes(k.seconds);
  return k;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x < 1e12 ? "%.0f" : "%.3g", x);
  return buf;
}

/// "2 controllers x 3136 sweep points x 5000 seeds": how a case's count came about.
std::string factors(const CaseCost& k, bool recorded) {
  return number(k.controllers) + (k.controllers == 1 ? " controller" : " controllers") + " x " + number(k.points) +
         " sweep points x " + (recorded ? number(k.recorded) + " recorded seeds" : number(k.seeds) + " seeds");
}

}  // namespace

double recording_bytes(double seconds) { return kRecordingCopies * kRecordingBytesPerSecond * seconds + kReplayPageBytes; }

namespace {

/// The plan's cases and whether it has a baseline, `with`'s where it has them.
struct PlanShape {
  const nlohmann::json* cases = nullptr;  // an array, or nothing
  double controllers = 1;
};

PlanShape shape_of(const nlohmann::json& plan, const nlohmann::json& with) {
  PlanShape s;
  if (!plan.is_object()) return s;
  const auto field = [&](const char* key) -> const nlohmann::json* {
    if (with.is_object() && with.contains(key)) return &with[key];
    return plan.contains(key) ? &plan[key] : nullptr;
  };
  const nlohmann::json* cases = field("cases");
  if (cases && cases->is_array()) s.cases = cases;
  s.controllers = field("baseline") ? 2 : 1;
  return s;
}

EvalCost cost_of(const PlanShape& s) {
  EvalCost total;
  if (!s.cases) return total;
  for (const nlohmann::json& c : *s.cases) {
    const EvalCost k = case_cost(c, s.controllers).cost;
    total.rollouts += k.rollouts;
    total.sim_seconds += k.sim_seconds;
    total.recording_bytes += k.recording_bytes;
  }
  return total;
}

std::optional<std::string> problem_of(const PlanShape& s, const EvalLimits& limits, const std::string& field_prefix) {
  const EvalCost total = cost_of(s);
  struct Limit {
    double EvalCost::*value;
    double limit;
    const char* unit;
    const char* flag;
  };
  const Limit checks[] = {{&EvalCost::rollouts, limits.rollouts, "rollouts", "--max-eval-rollouts"},
                          {&EvalCost::sim_seconds, limits.sim_seconds, "simulated seconds", "--max-eval-sim-seconds"},
                          {&EvalCost::recording_bytes, limits.recording_bytes, "bytes of recordings",
                           "--max-recording-bytes"}};
  for (const Limit& l : checks) {
    if (!(total.*l.value > l.limit)) continue;
    // The case that alone passes the limit, if one does: the field to fix.
    std::string field = "cases", how;
    double shown = total.*l.value;
    for (size_t i = 0; i < s.cases->size(); ++i) {
      const CaseCost k = case_cost((*s.cases)[i], s.controllers);
      if (k.cost.*l.value > l.limit) {
        field = "cases[" + std::to_string(i) + "]";
        how = factors(k, l.value == &EvalCost::recording_bytes);
        if (l.value == &EvalCost::sim_seconds) how += " x " + number(k.seconds) + " s";
        if (l.value == &EvalCost::recording_bytes) how += " x " + number(recording_bytes(k.seconds)) + " bytes";
        how += " = ";
        shown = k.cost.*l.value;
        break;
      }
    }
    return "field '" + field_prefix + field + "': " + how + number(shown) + " " + l.unit +
           (field == "cases" ? " in all" : "") + ", at most " + number(l.limit) + " (" + l.flag + ")";
  }
  return std::nullopt;
}

}  // namespace

EvalCost eval_plan_cost(const nlohmann::json& plan) { return cost_of(shape_of(plan, nlohmann::json())); }

std::optional<std::string> eval_cost_problem(const nlohmann::json& plan, const EvalLimits& limits,
                                             const std::string& field_prefix) {
  return problem_of(shape_of(plan, nlohmann::json()), limits, field_prefix);
}

std::optional<std::string> eval_cost_problem(const nlohmann::json& plan, const nlohmann::json& with,
                                             const EvalLimits& limits, const std::string& field_prefix) {
  return problem_of(shape_of(plan, with), limits, field_prefix);
}

void check_eval_cost(const nlohmann::json& plan, const std::string& origin, const EvalLimits& limits) {
  if (const auto problem = eval_cost_problem(plan, limits)) throw std::runtime_error(origin + ": " + *problem);
}

}  // namespace locomod
