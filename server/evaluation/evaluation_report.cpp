#include "server/evaluation/evaluation_report.h"

#include <cmath>

#include "core/metrics_json.h"
#include "server/evaluation/evaluation_recordings.h"

namespace locomod {

namespace {

nlohmann::json case_json(const EvalCase& c) {
  nlohmann::json j = {{"name", c.name},
                      {"scene", c.scene},
                      {"seconds", c.seconds},
                      {"stop_at_goal", c.stop_at_goal},
                      {"seeds", c.seeds},
                      {"sweep", c.sweep},
                      {"points", c.points()},
                      {"without", c.without},
                      {"remove_at", c.remove_at},
                      {"plot", c.plot},
                      {"record", c.record}};
  if (c.randomise.any()) j["randomise"] = sim::to_json(c.randomise);  // reports of other plans stay as they were
  if (c.exact) j["exact"] = true;
  return j;
}

/// A controller as report.json lists it: label, path, modules, replace (if any) and the jobs of
/// `jobs` its path or replace entries name.
nlohmann::json controller_json(const EvalController& c, const WeightJobs& jobs) {
  nlohmann::json entry = {{"label", c.label}, {"path", c.path}, {"modules", c.modules}};
  if (!c.replace.empty()) entry["replace"] = c.replace;  // reports of plans without stay as they were
  const auto name_job = [&](const std::string& name, const char* as) {
    const auto job = jobs.find(name);
    if (job == jobs.end()) return;
    nlohmann::json named = job->second;
    named["as"] = as;
    entry["jobs"].push_back(named);
  };
  name_job(c.path, "controller");
  for (const std::string& r : c.replace) name_job(r, "replace");
  return entry;
}

/// NaN (no valid rollout) as null, as the file will hold it, so that reports compare equal.
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace

nlohmann::json report_json(const EvalPlan& plan, const std::vector<EvalRollout>& rollouts,
                           const std::vector<EvalGroup>& groups, const std::vector<LearningCurves>& learning,
                           const WeightJobs& jobs) {
  const std::vector<EvalController> controllers = plan.controllers();
  std::vector<std::vector<SweepPoint>> points;
  nlohmann::json j = {{"format", "locomod.eval-report"},
                      {"version", 1},
                      {"plan", {{"name", plan.name}, {"path", plan.path}, {"robot", plan.robot}}},
                      {"controllers", nlohmann::json::array()},
                      {"cases", nlohmann::json::array()},
                      {"summary", nlohmann::json::array()},
                      {"rollouts", nlohmann::json::array()},
                      {"learning", nlohmann::json::array()},
                      {"recordings", nlohmann::json::array()}};
  for (const EvalController& c : controllers) j["controllers"].push_back(controller_json(c, jobs));
  for (const EvalCase& c : plan.cases) {
    j["cases"].push_back(case_json(c));
    points.push_back(c.points());
  }
  for (const EvalGroup& g : groups) {
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& [name, s] : g.metrics) metrics[name] = {{"mean", number(s.mean)}, {"sd", number(s.sd)}};
    j["summary"].push_back({{"controller", controllers[g.controller].label},
                            {"case", plan.cases[g.case_index].name},
                            {"point", points[g.case_index][g.point]},
                            {"rollouts", g.rollouts},
                            {"successes", g.successes},
                            {"failed", g.failed},
                            {"success_rate", g.success_rate},
                            {"success_ci95", {g.success_ci95.lo, g.success_ci95.hi}},
                            {"metrics", metrics}});
  }
  for (const EvalRollout& r : rollouts)
    j["rollouts"].push_back({{"controller", controllers[r.controller].label},
                             {"case", plan.cases[r.case_index].name},
                             {"point", points[r.case_index][r.point]},
                             {"seed", r.seed},
                             {"success", rollout_succeeded(r.metrics)},
                             {"failure", r.failure},
                             {"metrics", to_json(r.metrics)},
                             {"rewards", r.rewards.is_null() ? nlohmann::json::object() : r.rewards}});
  for (const LearningCurves& l : learning) j["learning"].push_back(to_json(l));
  for (const EvalRollout& r : rollouts) {
    if (!r.recording) continue;
    const EvalCase& c = plan.cases[r.case_index];
    const std::string stem =
        "recordings/" + recording_stem(c.name, point_label(points[r.case_index][r.point]), controllers[r.controller].label, r.seed);
    j["recordings"].push_back({{"controller", controllers[r.controller].label},
                               {"case", c.name},
                               {"point", points[r.case_index][r.point]},
                               {"seed", r.seed},
                               {"file", stem + ".json"},
                               {"replay", stem + ".html"}});
  }
  return j;
}

}  // namespace locomod
