// A submitted job file checked in one pass: every field parse_job checks, and its scene loaded
// for its robot, so that an unknown scene is named beside the other problems, not after them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/execution/training_job.h"

namespace locomod {

/// What checking a job file found: the job when nothing is wrong; else every problem ("field
/// 'x': ...") and the fields of the file that could not be checked because of the others.
struct JobCheck {
  std::optional<TrainingJob> job;
  std::vector<std::string> problems;
  std::vector<std::string> unchecked;
};

/// Parses `file` as a submitted job (parse_job under `paths`) and loads its scene, by name only,
/// with the job's scene parameters for its robot. When other fields are wrong the scene is
/// still loaded, with its own defaults for the file's robot (or the default robot): a scene that
/// does not exist is a problem then too, and scene_params and scene_ranges are left unchecked.
JobCheck check_job_file(const nlohmann::json& file, const PluginRegistry& plugins, const JobPaths& paths);

}  // namespace locomod
