#include "server/jobs/job_check.h"

#include <algorithm>

#include "core/home.h"
#include "core/json_intake.h"
#include "server/execution/rollout_task.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace locomod {

namespace {

/// Why the scene cannot be loaded for the robot with these parameters, or "" when it can. A
/// submitted job names its scene, never a path: workers on other hosts resolve the name in
/// their own LOCOMOD_HOME, and a request must not make the server read files outside it.
std::string scene_problem(const std::string& scene, const std::map<std::string, double>& params, const std::string& robot) {
  if (!is_scene_name(scene))
    return "field 'scene': expected a scene name from environments/ (no paths here), got '" + printable(scene) + "'";
  try {
    sim::load_scene(scene, params, sim::robot_model(robot).scene_variables());
  } catch (const std::exception& e) {
    return "field 'scene': " + without_folder(e.what(), locomod_home());
  }
  return "";
}

/// The robot the file names when it is one by that name, else the default robot: what its
/// scene is loaded for when the job itself could not be read.
std::string robot_named(const nlohmann::json& file) {
  const auto robot = file.find("robot");
  if (robot == file.end() || !robot->is_string() || !is_scene_name(robot->get<std::string>())) return sim::kDefaultRobot;
  try {
    sim::robot_model(robot->get<std::string>());
    return robot->get<std::string>();
  } catch (const std::exception&) {
    return sim::kDefaultRobot;
  }
}

}  // namespace

JobCheck check_job_file(const nlohmann::json& file, const PluginRegistry& plugins, const JobPaths& paths) {
  JobCheck out;
  const std::string origin = "submitted job";
  try {
    TrainingJob job = parse_job(file, origin, plugins, paths);
    const std::string problem = scene_problem(job.scene, rollout_scene_params(job, 0), job.robot);
    if (problem.empty()) out.job = std::move(job);
    else out.problems.push_back(problem);
    return out;
  } catch (const JobError& e) {
    out.problems = e.problems();
  } catch (const std::exception& e) {
    out.problems = {e.what()};
  }
  const auto scene = file.is_object() ? file.find("scene") : file.end();
  if (scene == file.end() || !scene->is_string()) return out;  // parse_job named what is wrong with it
  const std::string problem = scene_problem(scene->get<std::string>(), {}, robot_named(file));
  if (!problem.empty() && std::find(out.problems.begin(), out.problems.end(), problem) == out.problems.end())
    out.problems.push_back(problem);
  for (const char* field : {"scene_params", "scene_ranges"})
    if (file.contains(field)) out.unchecked.push_back(field);
  return out;
}

}  // namespace locomod
