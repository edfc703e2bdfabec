// `locomod eval PLAN.json`: run a controller (and a baseline) over the plan's cases, seeds and
// sweeps; write report.json, report.csv, a self-contained report.html and the recordings
// (with replay pages) of the rollouts the plan records.
#include <cstdio>
#include <memory>
#include <optional>

#include "core/plugin_registry.h"
#include "server/cli/commands.h"
#include "server/cli/data_path.h"
#include "server/cli/eval_limit_options.h"
#include "server/evaluation/plan_evaluation.h"
#include "server/evaluation/evaluation_table.h"
#include "sim/controller_assembly.h"
#include "server/execution/local_pool.h"

namespace locomod::cli {

namespace {

struct EvalArgs {
  std::string plan, out;
  std::string robot;  // replaces the plan's robot when given
  int workers = 0;
  bool json = false;
  EvalLimits limits;
};

void print_progress(const EvalPlan& plan, size_t done, size_t total, const EvalRollout& r) {
  const EvalCase& c = plan.cases[r.case_index];
  std::fprintf(stderr, "eval %zu/%zu  %s  %s  %s  seed %llu: %s, distance %.3f m\n", done, total,
               plan.controllers()[r.controller].label.c_str(), c.name.c_str(), point_label(c.points()[r.point]).c_str(),
               static_cast<unsigned long long>(r.seed),
               !r.failure.empty()             ? r.failure.c_str()
               : rollout_succeeded(r.metrics) ? "success"
                                              : "no success",
               r.metrics.distance_m);
}

void evaluate(const EvalArgs& a) {
  const PlanFile file = read_plan_file(a.plan, a.robot, a.limits);
  const EvalPlan& plan = file.plan;
  const std::string out = a.out.empty() ? "out/eval/" + plan.name : a.out;
  LocalPool executor(std::make_shared<const PluginRegistry>(PluginRegistry::load_default()), a.workers);

  std::fprintf(stderr, "evaluating plan '%s' on %d workers -> %s\n", plan.name.c_str(), executor.workers(), out.c_str());
  // The files as found (plan folder, working directory, LOCOMOD_HOME), so a run says what it ran.
  for (const EvalController& c : plan.controllers()) {
    std::string files = c.path;
    for (const std::string& m : c.modules) files += " + " + m;
    std::fprintf(stderr, "  %s: %s\n", c.label.c_str(), files.c_str());
    // A module learned with other constants runs with them (docs/controller.md): say which.
    for (const ControllerModuleSpec& m : read_controller_spec(c.path, c.modules).modules) {
      std::string params;
      for (const auto& [name, value] : m.weights.params) params += " " + name + "=" + nlohmann::json(value).dump();
      if (!params.empty()) std::fprintf(stderr, "    %s runs with%s\n", m.name.c_str(), params.c_str());
    }
  }
  const EvalReport report_files = evaluate_plan(
      file, out, executor,
      [&](size_t done, size_t total, const EvalRollout& r) { print_progress(plan, done, total, r); },
      [](const std::string& w) { std::fprintf(stderr, "warning: %s\n", w.c_str()); }, a.limits.recording_bytes);
  const nlohmann::json& report = report_files.json;
  if (a.json) {
    std::printf("%s\n", nlohmann::json({{"out", out}, {"summary", report["summary"]}}).dump().c_str());
  } else {
    std::printf("%s", report_table(plan, report_files.groups).c_str());
    std::printf("reports: %s/report.{json,csv,html}\n", out.c_str());
    if (!report["recordings"].empty())
      std::printf("recordings: %zu in %s/recordings (replay pages next to them)\n", report["recordings"].size(),
                  out.c_str());
  }
}

}  // namespace

void register_eval(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd =
      app.add_subcommand("eval", "Evaluate a controller over scenes, seeds and parameter sweeps; write reports");
  cmd->add_option("plan", a->plan, "Evaluation plan (JSON, format locomod.eval); see docs/evaluation.md")
      ->required()
      ->transform(data_file());
  cmd->add_option("--out", a->out, "Output folder (default: out/eval/<plan name>)");
  cmd->add_option("--robot", a->robot, "Robot name (robots/NAME.json) or robot file, instead of the plan's \"robot\"");
  cmd->add_option("--workers", a->workers, "Worker threads (default: one per core)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", a->json, "Print the summary as one JSON object instead of the table");
  add_eval_limit_options(cmd, a->limits);
  cmd->callback([a] { evaluate(*a); });
}

}  // namespace locomod::cli
