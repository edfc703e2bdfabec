// The replay page of one recorded rollout (`locomod view`, and `locomod eval` for the rollouts
// a plan records): the robot and scene in 3-D over time, with joint and contribution plots.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "server/evaluation/evaluation_html.h"

namespace locomod {

/// The pieces of a replay page. three.js (npm, server/evaluation/web/node_modules/three) is optional:
/// without it `three_note` says how to get the 3-D view and the page shows the plots only.
struct ReplayAssets {
  std::string page;           // replay_template.html
  std::string script;         // replay.js
  std::string traces_script;  // trace_plots.js
  std::string cursor_script;  // time_cursor.js
  PlotLibrary plots;
  std::string three_import_map;  // {"imports": {...}}: three.js and ground_grid.js as data: URLs
  std::string three_note;
};

/// Reads the template and scripts (std::runtime_error naming a missing file) and, when
/// installed, uPlot and three.js.
ReplayAssets load_replay_assets(const std::string& web_folder);

/// Checks that j is a recording of sim::Recorder (format "locomod.recording", version 2) with
/// consistent sizes; throws std::runtime_error naming `origin` and the field otherwise.
void check_recording(const nlohmann::json& j, const std::string& origin);
/// Reads and checks a recording file.
nlohmann::json read_recording(const std::string& path);

/// The page: the recording and its trace (evaluation_recordings.h) inlined with the scripts.
/// `title` names the rollout, `summary` is one line about it.
std::string render_replay_html(const nlohmann::json& recording, const std::string& title, const std::string& summary,
                               const ReplayAssets& assets);

}  // namespace locomod
