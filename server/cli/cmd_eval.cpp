// `locomod eval PLAN.json`: run a controller (and a baseline) over the plan's cases, seeds and
// sweeps; write report.json, report.csv and a self-contained report.html.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/atomic_file.h"
#include "core/plugin_registry.h"
#include "server/cli/commands.h"
#include "server/evaluation_csv.h"
#include "server/evaluation_html.h"
#include "server/evaluation_report.h"
#include "server/evaluation_table.h"

namespace locomod::cli {

namespace {

struct EvalArgs {
  std::string plan, out;
  int workers = 0;
  bool json = false;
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
  const EvalPlan plan = read_eval_plan(a.plan);
  const std::string out = a.out.empty() ? "out/eval/" + plan.name : a.out;
  const PluginRegistry plugins = PluginRegistry::load_default();
  std::vector<LearningCurves> learning;
  for (const LearningGroup& g : plan.learning) learning.push_back(read_learning_curves(g));

  ThreadPool pool(a.workers);
  std::fprintf(stderr, "evaluating plan '%s' on %d workers -> %s\n", plan.name.c_str(), pool.threads(), out.c_str());
  const std::vector<EvalRollout> rollouts =
      run_evaluation(plan, plugins, pool,
                     [&](size_t done, size_t total, const EvalRollout& r) { print_progress(plan, done, total, r); });
  const std::vector<EvalGroup> groups = summarise(rollouts);
  const nlohmann::json report = report_json(plan, rollouts, groups, learning);

  std::filesystem::create_directories(out);
  write_file_atomically(out + "/report.json", report.dump(2) + "\n");
  write_file_atomically(out + "/report.csv", report_csv(plan, rollouts));
  try {
    const ReportAssets assets = load_report_assets(default_web_folder());
    if (!assets.library_note.empty()) std::fprintf(stderr, "warning: %s\n", assets.library_note.c_str());
    write_file_atomically(out + "/report.html", render_report_html(report, assets));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: no report.html: %s\n", e.what());
  }
  if (a.json) {
    std::printf("%s\n", nlohmann::json({{"out", out}, {"summary", report["summary"]}}).dump().c_str());
  } else {
    std::printf("%s", report_table(plan, groups).c_str());
    std::printf("reports: %s/report.{json,csv,html}\n", out.c_str());
  }
}

}  // namespace

void register_eval(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd =
      app.add_subcommand("eval", "Evaluate a controller over scenes, seeds and parameter sweeps; write reports");
  cmd->add_option("plan", a->plan, "Evaluation plan (JSON, format locomod.eval); see docs/evaluation.md")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Output folder (default: out/eval/<plan name>)");
  cmd->add_option("--workers", a->workers, "Worker threads (default: one per core)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", a->json, "Print the summary as one JSON object instead of the table");
  cmd->callback([a] { evaluate(*a); });
}

}  // namespace locomod::cli
