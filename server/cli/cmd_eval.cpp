// `locomod eval PLAN.json`: run a controller (and a baseline) over the plan's cases, seeds and
// sweeps; write report.json, report.csv, a self-contained report.html and the recordings
// (with replay pages) of the rollouts the plan records.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/atomic_file.h"
#include "core/plugin_registry.h"
#include "server/cli/commands.h"
#include "server/evaluation/evaluation_csv.h"
#include "server/evaluation/evaluation_html.h"
#include "server/evaluation/evaluation_recordings.h"
#include "server/evaluation/evaluation_replay.h"
#include "server/evaluation/evaluation_report.h"
#include "server/evaluation/evaluation_table.h"
#include "server/execution/controller_assembly.h"

namespace locomod::cli {

namespace {

struct EvalArgs {
  std::string plan, out;
  std::string robot;  // replaces the plan's robot when given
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

std::optional<ReplayAssets> replay_assets() {
  try {
    ReplayAssets a = load_replay_assets(default_web_folder());
    for (const std::string& note : {a.plots.note, a.three_note})
      if (!note.empty()) std::fprintf(stderr, "warning: replay pages: %s\n", note.c_str());
    return a;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: no replay pages: %s\n", e.what());
    return std::nullopt;
  }
}

/// Writes every recorded rollout's recording and replay page (the files the report's
/// "recordings" name) and returns those entries with each one's plot data ("trace") added,
/// for report.html.
nlohmann::json write_recordings(const std::string& out, const nlohmann::json& listed,
                                const std::vector<EvalRollout>& rollouts) {
  nlohmann::json entries = listed;
  if (entries.empty()) return entries;
  std::filesystem::create_directories(out + "/recordings");
  const std::optional<ReplayAssets> assets = replay_assets();
  size_t i = 0;
  for (const EvalRollout& r : rollouts) {
    if (!r.recording) continue;
    nlohmann::json& entry = entries[i++];
    const nlohmann::json recording = r.recording->to_json();
    const std::string label = entry["controller"];
    write_file_atomically(out + "/" + entry["file"].get<std::string>(), recording.dump() + "\n");
    entry["trace"] = recording_trace(recording, label);
    if (!assets) continue;
    const std::string summary = label + ", case " + entry["case"].get<std::string>() + ", seed " +
                                std::to_string(r.seed) + ": " +
                                (!r.failure.empty() ? r.failure : rollout_succeeded(r.metrics) ? "success" : "no success");
    write_file_atomically(out + "/" + entry["replay"].get<std::string>(),
                          render_replay_html(recording, std::filesystem::path(entry["file"].get<std::string>()).stem(),
                                             summary, *assets));
  }
  return entries;
}

void evaluate(const EvalArgs& a) {
  EvalPlan plan = read_eval_plan(a.plan);
  if (!a.robot.empty()) plan.robot = a.robot;
  const std::string out = a.out.empty() ? "out/eval/" + plan.name : a.out;
  const PluginRegistry plugins = PluginRegistry::load_default();
  std::vector<LearningCurves> learning;
  for (const LearningGroup& g : plan.learning) learning.push_back(read_learning_curves(g));

  ThreadPool pool(a.workers);
  std::fprintf(stderr, "evaluating plan '%s' on %d workers -> %s\n", plan.name.c_str(), pool.threads(), out.c_str());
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
  const std::vector<EvalRollout> rollouts =
      run_evaluation(plan, plugins, pool,
                     [&](size_t done, size_t total, const EvalRollout& r) { print_progress(plan, done, total, r); });
  const std::vector<EvalGroup> groups = summarise(rollouts);
  const nlohmann::json report = report_json(plan, rollouts, groups, learning);

  std::filesystem::create_directories(out);
  write_file_atomically(out + "/report.json", report.dump(2) + "\n");
  write_file_atomically(out + "/report.csv", report_csv(plan, rollouts));
  nlohmann::json page = report;
  page["recordings"] = write_recordings(out, report["recordings"], rollouts);
  try {
    const ReportAssets assets = load_report_assets(default_web_folder());
    if (!assets.library_note.empty()) std::fprintf(stderr, "warning: %s\n", assets.library_note.c_str());
    write_file_atomically(out + "/report.html", render_report_html(page, assets));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: no report.html: %s\n", e.what());
  }
  if (a.json) {
    std::printf("%s\n", nlohmann::json({{"out", out}, {"summary", report["summary"]}}).dump().c_str());
  } else {
    std::printf("%s", report_table(plan, groups).c_str());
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
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Output folder (default: out/eval/<plan name>)");
  cmd->add_option("--robot", a->robot, "Robot name (robots/NAME.json) or robot file, instead of the plan's \"robot\"");
  cmd->add_option("--workers", a->workers, "Worker threads (default: one per core)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", a->json, "Print the summary as one JSON object instead of the table");
  cmd->callback([a] { evaluate(*a); });
}

}  // namespace locomod::cli
