#include "server/jobs/eval_service.h"

#include <algorithm>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "core/home.h"
#include "core/json_intake.h"
#include "server/evaluation/evaluation_learning.h"
#include "server/evaluation/evaluation_output.h"
#include "server/evaluation/evaluation_plan.h"
#include "server/evaluation/evaluation_report.h"
#include "server/execution/evaluation_work.h"
#include "server/execution/training_job.h"
#include "server/jobs/storage_full.h"

namespace locomod {

namespace {

namespace fs = std::filesystem;

constexpr const char* kEvalWork = "eval";
constexpr const char* kJobPrefix = "job:";
/// Where a plan named by its path may be: plans are documents, not weights.
const std::vector<std::string> kPlanFolders = {"plans", "jobs"};
const std::vector<std::string> kReportFiles = {"report.html", "report.json", "report.csv"};

/// The job a "job:<id>" name stands for, or nothing for a name of another kind.
std::optional<std::string> job_named(const std::string& name) {
  if (name.rfind(kJobPrefix, 0) != 0) return std::nullopt;
  return name.substr(std::string(kJobPrefix).size());
}

/// The jobs of this server whose weights the plan's controllers run, as its report names them: a
/// job deleted meanwhile by its id alone.
WeightJobs weight_jobs(const EvalPlan& plan, JobService& jobs) {
  WeightJobs out;
  for (const EvalController& c : plan.controllers()) {
    std::vector<std::string> names = c.replace;
    names.push_back(c.path);
    for (const std::string& name : names)
      if (const auto id = job_named(name)) {
        const auto job = jobs.get(*id);
        out[name] = {{"id", *id}, {"name", job ? job->name : ""}};
      }
  }
  return out;
}

/// A job's mean reward per committed iteration.
std::vector<double> job_curve(JobService& jobs, const std::string& id) {
  std::vector<double> curve;
  for (const nlohmann::json& it : jobs.curve(id)) curve.push_back(it.at("mean").get<double>());
  return curve;
}

/// A submitted plan's names: files and learning runs under the server tree's weights/, jobs/
/// and environments/ (as a submitted job's) or "job:<id>" of this server; scenes and robots by name.
PlanNames server_names(JobService& jobs, const std::string& data_dir) {
  const JobPaths paths{{locomod_home()}, true, data_dir};
  const auto job = [&jobs](const std::string& id) {
    if (!is_id(IdKind::job, id) || !jobs.get(id)) throw std::runtime_error("no job '" + printable(id) + "' on this server");
    return id;
  };
  PlanNames names;
  names.file = [&jobs, paths, job](const std::string& p) {
    if (const auto id = job_named(p)) {
      const auto definition = jobs.definition(job(*id));
      const std::string kind = kept_weight_set(definition ? (*definition)["job"] : nlohmann::json());
      const auto file = jobs.weights_file(*id, kind);
      if (!file) throw std::runtime_error("job '" + *id + "' has no " + kind + " weights yet (no finished iteration" +
                                          (kind == "best_holdout" ? " scored on its held-out seeds)" : ")"));
      return *file;
    }
    const std::string found = confined_path(p, paths);
    if (found.empty())
      throw std::runtime_error("no file '" + printable(p) + "' under the server tree's weights/, jobs/ or environments/");
    return found;
  };
  names.learning_run = [&jobs, paths, job](const std::string& p) {
    if (const auto id = job_named(p)) {
      if (jobs.curve(job(*id)).empty()) throw std::runtime_error("job '" + *id + "' has no finished iteration yet");
      return p;
    }
    const std::string found = confined_path(p, paths, kConfinedFolders, true);
    if (found.empty() || !fs::is_regular_file(found + "/log.csv"))
      throw std::runtime_error("no folder with a log.csv at '" + printable(p) +
                               "' under the server tree's weights/, jobs/ or environments/ (or name a job: job:<id>)");
    return found;
  };
  names.scene = [](const std::string& s) {
    if (!is_scene_name(s))
      throw std::runtime_error("expected a scene name from environments/ (no paths here), got '" + printable(s) + "'");
  };
  names.robot = [](const std::string& r) {
    if (!is_robot_name(r))
      throw std::runtime_error("expected the name of a robot under the server tree's robots/ (letters, digits, '_', '-')");
  };
  return names;
}

/// The learning curves as the report shows them, stored at submission: a job's curve keeps
/// growing while it trains, and the report must not change when an evaluation resumes.
nlohmann::json learning_json(const EvalPlan& files, const EvalPlan& written, JobService& jobs) {
  nlohmann::json out = nlohmann::json::array();
  for (const LearningCurves& c : plan_learning(files, written, [&jobs](const std::string& run) {
         const auto id = job_named(run);
         return id ? job_curve(jobs, *id) : run_folder_curve(run);
       }))
    out.push_back({{"label", c.label}, {"runs", c.runs}, {"curves", c.curves}});
  return out;
}

std::vector<LearningCurves> learning_from_json(const nlohmann::json& j) {
  std::vector<LearningCurves> out;
  for (const nlohmann::json& g : j)
    out.push_back(learning_curves(g.at("label").get<std::string>(), g.at("runs").get<std::vector<std::string>>(),
                                  g.at("curves").get<std::vector<std::vector<double>>>()));
  return out;
}

}  // namespace

PlanError::PlanError(std::vector<std::string> problems)
    : std::runtime_error([&] {
        std::string msg = "invalid evaluation plan";
        for (const std::string& p : problems) msg += "\n  " + p;
        return msg;
      }()),
      problems_(std::move(problems)) {}

EvalService::EvalService(EvalServiceOptions options, JobService& jobs)
    : options_(std::move(options)),
      jobs_(jobs),
      store_(options_.data_dir + "/locomod.db", options_.durable),  // the job service made the folder
      lane_(jobs_.pool().add_lane(kEvalWork, options_.max_running, options_.storage_retry_s,
                                  [this](const std::string& id, const RunControl& control) { return run(id, control); })) {
  for (const std::string& id : store_.unfinished()) {
    jobs_.pool().queue(kEvalWork, id);
    spdlog::info("evaluation {}: resuming", id);
  }
}

EvalService::~EvalService() = default;

std::string EvalService::submit(const nlohmann::json& plan_json, const std::string& origin, const std::string& given_id) {
  if (!given_id.empty() && !is_id(IdKind::eval, given_id)) throw std::invalid_argument("not an evaluation id: " + given_id);
  if (!given_id.empty() && store_.get(given_id)) return given_id;
  // First, before even a copy: a plan that would cost too much is refused on its counts alone.
  if (const auto problem = eval_cost_problem(plan_json, options_.limits)) throw PlanError({origin + ": " + *problem});
  StoredEval eval{origin, plan_json, {}, {}, {}};
  std::string name;
  size_t total = 0;
  try {
    const EvalPlan files = parse_eval_plan(plan_json, origin, server_names(jobs_, options_.data_dir), options_.limits);
    const EvaluationWork work = evaluation_work(files);
    total = work.rollouts().size();
    // Assembled once here so that a plugin missing or weights that do not fit are a 400, not a
    // failed evaluation. The registry outlives this context: the job service owns it.
    const std::shared_ptr<const PluginRegistry> unowned(std::shared_ptr<const PluginRegistry>(), &jobs_.plugins());
    RolloutJob(work).context(unowned);
    const EvalPlan written = parse_eval_plan(plan_json, origin, names_as_written());
    name = written.name;
    eval.work = to_json(work);
    eval.learning = learning_json(files, written, jobs_);
  } catch (const std::exception& e) {
    throw PlanError({without_server_folders(e.what(), options_.data_dir)});
  }
  const std::string id = given_id.empty() ? new_id(IdKind::eval) : given_id;
  store_.create(id, name, eval, int(total));
  changed(id);  // before a runner can take it: listeners see it queued first
  jobs_.pool().queue(kEvalWork, id);
  return id;
}

std::optional<std::string> EvalService::evaluate_job(const std::string& job_id, const nlohmann::json& plan) {
  if (!is_id(IdKind::job, job_id) || !jobs_.get(job_id)) return std::nullopt;
  nlohmann::json p = plan;
  std::string origin = "submitted plan";
  if (plan.is_string()) {
    origin = plan.get<std::string>();
    const std::string file = confined_path(origin, JobPaths{{locomod_home()}, true, options_.data_dir}, kPlanFolders);
    if (file.empty())
      throw PlanError({"field 'plan': no plan '" + printable(origin) + "' under the server tree's plans/ or jobs/"});
    try {
      p = read_json_file(file);
    } catch (const std::exception& e) {
      throw PlanError({"field 'plan': " + without_server_folders(e.what(), options_.data_dir)});
    }
  }
  if (!p.is_object()) throw PlanError({"field 'plan': expected an evaluation plan or the path of one"});
  // The controller in its object form, with the job's weights put in by "replace".
  nlohmann::json& c = p["controller"];
  if (!c.is_object()) c = {{"controller", c}};
  if (!c.contains("replace")) c["replace"] = nlohmann::json::array();
  if (c["replace"].is_array()) c["replace"].push_back(kJobPrefix + job_id);
  return submit(p, origin);
}

std::string EvalService::report_dir(const std::string& id) const { return options_.data_dir + "/evals/" + id; }

std::optional<std::string> EvalService::report_file(const std::string& id, const std::string& name) {
  const auto eval = store_.get(id);
  if (!eval || eval->status != JobStatus::done) return std::nullopt;
  const std::string dir = report_dir(id);
  bool known = std::count(kReportFiles.begin(), kReportFiles.end(), name) > 0;
  if (!known && name.rfind("recordings/", 0) == 0) {
    // Only what the report lists: a name from the request never reaches the file system unchecked.
    const nlohmann::json report = read_json_file(dir + "/report.json");
    for (const nlohmann::json& r : report.at("recordings")) known = known || r.at("file") == name || r.at("replay") == name;
  }
  if (!known || !fs::is_regular_file(dir + "/" + name)) return std::nullopt;
  return dir + "/" + name;
}

bool EvalService::cancel(const std::string& id) {
  switch (jobs_.pool().cancel(kEvalWork, id)) {
    case Cancelled::waiting:
      mark_cancelled(id);
      jobs_.pool().left(kEvalWork, id);
      return true;
    case Cancelled::stopped:
      changed(id);
      return true;
    case Cancelled::not_held:
      break;
  }
  return store_.get(id).has_value();
}

void EvalService::mark_cancelled(const std::string& id) {
  try {
    store_.set_status(id, JobStatus::cancelled);
  } catch (const StorageFull&) {
    return;  // still full: the evaluation stays unfinished and resumes at the next start
  }
  changed(id);
}

bool EvalService::remove(const std::string& id) {
  if (!cancel(id)) return false;
  std::error_code ec;
  fs::remove_all(report_dir(id), ec);
  return store_.remove(id);
}

void EvalService::changed(const std::string& id) {
  if (!options_.on_change) return;
  if (const auto e = store_.get(id)) options_.on_change(to_json(*e));
}

std::optional<std::string> EvalService::run(const std::string& id, const RunControl& control) {
  Executor& executor = jobs_.executor();
  try {
    StoredEval stored = store_.load(id);
    // Checked again: a plan stored under higher limits fails here, saying why, before it is built.
    const EvalPlan plan = parse_eval_plan(stored.plan, stored.origin, names_as_written(), options_.limits);
    const EvaluationWork work = evaluation_work_from_json(stored.work);
    store_.set_status(id, JobStatus::running);
    changed(id);
    std::map<int, RolloutOutcome> done = std::move(stored.outcomes);
    const bool finished = run_evaluation_batches(id, work, executor, options_.batch, done,
                                                 [&](const std::vector<RolloutOutcome>& outcomes) {
                                                   store_.commit_rollouts(id, outcomes);
                                                   changed(id);
                                                 },
                                                 &control.stop);
    if (!finished && !control.cancelled) return std::nullopt;  // shutdown: resumes at the next start
    if (finished) {
      finish(id, plan, work, stored.learning, done);
    } else {
      executor.forget(id);
      store_.set_status(id, JobStatus::cancelled);
    }
  } catch (const StorageFull& e) {
    executor.forget(id);
    spdlog::warn("evaluation {}: paused, no room to store ({}); tries again in {} s", id, e.what(),
                 options_.storage_retry_s);
    return std::string(e.what());  // stays unfinished in the database meanwhile
  } catch (const std::exception& e) {
    executor.forget(id);
    spdlog::error("evaluation {}: failed: {}", id, e.what());
    try {
      store_.set_status(id, JobStatus::failed, without_server_folders(e.what(), options_.data_dir));
    } catch (const StorageFull& full) {
      return std::string(full.what());
    }
  }
  changed(id);
  return std::nullopt;
}

void EvalService::finish(const std::string& id, const EvalPlan& plan, const EvaluationWork& work,
                         const nlohmann::json& learning, const std::map<int, RolloutOutcome>& done) {
  write_evaluation_report(report_dir(id), plan, eval_rollouts(plan, work, done), learning_from_json(learning),
                          [&](const std::string& w) { spdlog::warn("evaluation {}: {}", id, w); },
                          options_.limits.recording_bytes, weight_jobs(plan, jobs_));
  store_.set_status(id, JobStatus::done);
  spdlog::info("evaluation {}: done, {} rollouts", id, done.size());
}

}  // namespace locomod
