#include "server/evaluation/evaluation_output.h"

#include <filesystem>
#include <optional>

#include "core/atomic_file.h"
#include "server/evaluation/evaluation_csv.h"
#include "server/evaluation/evaluation_html.h"
#include "server/evaluation/evaluation_recordings.h"
#include "server/evaluation/evaluation_replay.h"
#include "server/evaluation/evaluation_report.h"

namespace locomod {

namespace {

using Warn = std::function<void(const std::string&)>;

std::optional<ReplayAssets> replay_assets(const Warn& warn) {
  try {
    ReplayAssets a = load_replay_assets(default_web_folder());
    for (const std::string& note : {a.plots.note, a.three_note})
      if (!note.empty()) warn("replay pages: " + note);
    return a;
  } catch (const std::exception& e) {
    warn(std::string("no replay pages: ") + e.what());
    return std::nullopt;
  }
}

/// Writes every recorded rollout's recording and replay page (the files the report's
/// "recordings" name) within `quota` bytes and returns the entries written with each one's plot
/// data ("trace") added, for report.html.
nlohmann::json write_recordings(const std::string& out, const nlohmann::json& listed,
                                const std::vector<EvalRollout>& rollouts, const Warn& warn, double quota) {
  nlohmann::json entries = listed, kept = nlohmann::json::array();
  if (entries.empty()) return entries;
  std::filesystem::create_directories(out + "/recordings");
  const std::optional<ReplayAssets> assets = replay_assets(warn);
  size_t i = 0;
  double written = 0;
  for (const EvalRollout& r : rollouts) {
    if (!r.recording) continue;
    nlohmann::json& entry = entries[i++];
    const nlohmann::json& recording = *r.recording;
    const std::string label = entry["controller"];
    const std::string text = recording.dump() + "\n";
    const std::string summary = label + ", case " + entry["case"].get<std::string>() + ", seed " +
                                std::to_string(r.seed) + ": " +
                                (!r.failure.empty() ? r.failure : rollout_succeeded(r.metrics) ? "success" : "no success");
    const std::string page =
        assets ? render_replay_html(recording, std::filesystem::path(entry["file"].get<std::string>()).stem(), summary,
                                    *assets)
               : std::string();
    if (written + double(text.size() + page.size()) > quota) {
      warn(entry["file"].get<std::string>() + " not written: the recordings would pass the quota of " +
           std::to_string(static_cast<long long>(quota)) + " bytes (--max-recording-bytes)");
      continue;
    }
    written += double(text.size() + page.size());
    write_file_atomically(out + "/" + entry["file"].get<std::string>(), text);
    entry["trace"] = recording_trace(recording, label);
    if (assets) write_file_atomically(out + "/" + entry["replay"].get<std::string>(), page);
    kept.push_back(entry);
  }
  return kept;
}

}  // namespace

EvalReport write_evaluation_report(const std::string& out, const EvalPlan& plan, const std::vector<EvalRollout>& rollouts,
                                   const std::vector<LearningCurves>& learning, const Warn& warn,
                                   double recording_quota, const WeightJobs& jobs) {
  EvalReport report;
  report.groups = summarise(rollouts);
  report.json = report_json(plan, rollouts, report.groups, learning, jobs);
  std::filesystem::create_directories(out);
  write_file_atomically(out + "/report.json", report.json.dump(2) + "\n");
  write_file_atomically(out + "/report.csv", report_csv(plan, rollouts));
  nlohmann::json page = report.json;
  page["recordings"] = write_recordings(out, report.json["recordings"], rollouts, warn, recording_quota);
  try {
    const ReportAssets assets = load_report_assets(default_web_folder());
    if (!assets.library_note.empty()) warn(assets.library_note);
    write_file_atomically(out + "/report.html", render_report_html(page, assets));
  } catch (const std::exception& e) {
    warn(std::string("no report.html: ") + e.what());
  }
  return report;
}

}  // namespace locomod
