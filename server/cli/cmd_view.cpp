// `locomod view RECORDING.json`: one self-contained HTML page that replays a recorded rollout.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "server/cli/commands.h"
#include "server/evaluation/evaluation_replay.h"

namespace locomod::cli {

namespace {

struct ViewArgs {
  std::string recording, out;
};

void view(const ViewArgs& a) {
  const nlohmann::json recording = read_recording(a.recording);
  const std::string out =
      a.out.empty() ? std::filesystem::path(a.recording).replace_extension(".html").string() : a.out;
  const ReplayAssets assets = load_replay_assets(default_web_folder());
  for (const std::string& note : {assets.plots.note, assets.three_note})
    if (!note.empty()) std::fprintf(stderr, "warning: %s\n", note.c_str());
  const nlohmann::json& frames = recording["frames"];
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f s", frames.back()["t"].get<double>());
  const std::string summary = "scene " + recording["scene"].value("name", std::string("?")) + ", " +
                              std::to_string(frames.size()) + " frames up to " + seconds + "; recording " +
                              a.recording;
  write_file_atomically(out, render_replay_html(recording, std::filesystem::path(a.recording).stem().string(),
                                                summary, assets));
  std::printf("replay: %s\n", out.c_str());
}

}  // namespace

void register_view(CLI::App& app) {
  auto a = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "Write a self-contained HTML page that replays a recorded rollout");
  cmd->add_option("recording", a->recording, "Recording (locomod rollout --record, or an eval plan's \"record\")")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "The page to write (default: the recording with .html)");
  cmd->callback([a] { view(*a); });
}

}  // namespace locomod::cli
