#include "server/jobs/job_service.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "core/home.h"
#include "core/printf_text.h"
#include "server/jobs/storage_full.h"
#include "server/training/training_loop.h"

namespace locomod {

namespace {

/// Commits each finished iteration, queues its weight files, then calls `committed` with the
/// iteration's number.
class StoreObserver : public TrainingObserver {
 public:
  StoreObserver(JobStore& store, WeightFiles& weights,
                std::function<void(const IterationRecord&, double seconds)> committed)
      : store_(store), weights_(weights), committed_(std::move(committed)), last_(Clock::now()) {}

  void iteration_done(const TrainingRun& run, const IterationRecord& record) override {
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    store_.commit_iteration(run_progress(run), record, seconds);
    weights_.write_later(run);
    last_ = now;
    committed_(record, seconds);
  }

 private:
  using Clock = std::chrono::steady_clock;
  JobStore& store_;
  WeightFiles& weights_;
  std::function<void(const IterationRecord&, double)> committed_;
  Clock::time_point last_;
};

std::string database_in(const std::string& data_dir) {
  std::filesystem::create_directories(data_dir);
  return data_dir + "/locomod.db";
}

TrainingRun restore(const std::string& id, const StoredJob& stored, const PluginRegistry& plugins) {
  TrainingJob job = training_job_from_json(stored.job, plugins);
  if (stored.state.is_null()) return TrainingRun(id, std::move(job));
  return TrainingRun::resume(id, std::move(job), stored.state);
}

constexpr const char* kJobWork = "job";

/// "iteration 3/100: reward mean 1.2 max 2.5 min 0.1, sigma 0.05, 2 of 8 rollouts failed (first:
/// ...), 1.3 s": an iteration as the job's log keeps it.
std::string iteration_line(const IterationRecord& r, int iterations, double seconds) {
  std::string line = printf_text("iteration %d/%d: reward mean %.4g max %.4g min %.4g, sigma %.4g", r.iteration + 1,
                                 iterations, r.mean, r.max, r.min, r.sigma);
  if (r.failures) {
    const auto failed = std::find_if(r.outcomes.begin(), r.outcomes.end(),
                                     [](const RolloutOutcome& o) { return !o.failure.empty(); });
    line += printf_text(", %d of %zu rollouts failed", r.failures, r.outcomes.size());
    if (failed != r.outcomes.end()) line += " (first: " + failed->failure + ")";
  }
  return line + printf_text(", %.3g s", seconds);
}

}  // namespace

JobService::JobService(JobServiceOptions options, std::shared_ptr<const PluginRegistry> plugins,
                       std::shared_ptr<Executor> executor, JobEvents events)
    : options_(std::move(options)),
      plugins_(std::move(plugins)),
      executor_(std::move(executor)),
      events_(std::move(events)),
      store_(database_in(options_.data_dir), options_.durable),
      weights_(options_.data_dir + "/weights"),
      lane_(pool_.add_lane(kJobWork, options_.max_running, options_.storage_retry_s,
                           [this](const std::string& id, const RunControl& control) { return train(id, control); },
                           {[this](const std::string& id) { announce(id); }, {}})) {
  for (const std::string& id : store_.unfinished()) {
    // The files may lag the database by the iteration that was being written at the crash.
    try {
      const StoredJob stored = store_.load(id);
      if (!stored.state.is_null()) weights_.write_now(restore(id, stored, *plugins_));
      pool_.queue(kJobWork, id);
      note(id, "info", "resuming after a restart of the server");
    } catch (const StorageFull& e) {
      pool_.queue(kJobWork, id);  // the files follow once there is room: the job pauses until then
      note(id, "warn", std::string("resuming without its weight files: ") + e.what());
    } catch (const std::exception& e) {
      set_status(id, JobStatus::failed, "cannot resume: " + without_server_folders(e.what(), options_.data_dir));
    }
  }
}

JobService::~JobService() = default;

std::string without_server_folders(const std::string& message, const std::string& data_dir) {
  return without_folder(without_folder(message, data_dir), locomod_home());  // the data folder may lie in the tree
}

std::string JobService::submit(const nlohmann::json& job_file, const std::string& given_id, const JobOrigin& from) {
  if (!given_id.empty() && !is_id(IdKind::job, given_id)) throw std::invalid_argument("not a job id: " + given_id);
  if (!given_id.empty() && store_.get(given_id)) return given_id;
  JobCheck checked = check(job_file);
  if (!checked.job) throw JobError("submitted job", checked.problems);
  const TrainingJob& job = *checked.job;
  const std::string id = given_id.empty() ? new_id(IdKind::job) : given_id;
  store_.create(id, job, job_file, from);
  note(id, "info", printf_text("submitted: %s on %s, %d iterations of %d rollouts of %g s", job.behaviour.c_str(),
                               job.robot.c_str(), job.iterations, job.rollouts, job.rollout_seconds) +
                       (from.campaign.empty() ? "" : " (step " + from.step + " of campaign " + from.campaign + ")"));
  announce(id);
  pool_.queue(kJobWork, id);
  return id;
}

JobCheck JobService::check(const nlohmann::json& job_file) const {
  return check_job_file(job_file, *plugins_, JobPaths{{locomod_home()}, true, options_.data_dir});
}

std::optional<nlohmann::json> JobService::definition(const std::string& id) {
  try {
    const StoredJob stored = store_.load(id);
    return nlohmann::json{{"job", stored.job}, {"submitted", stored.submitted}};
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // JobStore::load's answer for no such job
  }
}

std::vector<JobSummary> JobService::list() { return list(ListQuery{}).rows; }

ListPage<JobSummary> JobService::list(const ListQuery& q) {
  ListPage<JobSummary> out = store_.query(q);
  for (JobSummary& j : out.rows) j = shown(std::move(j));
  return out;
}

bool JobService::annotate(const std::string& id, const JobNotes& change) {
  if (!store_.annotate(id, change)) return false;
  announce(id);
  return true;
}

std::optional<JobSummary> JobService::get(const std::string& id) {
  auto job = store_.get(id);
  if (job) job = shown(std::move(*job));
  return job;
}

JobSummary JobService::shown(JobSummary job) {
  if (auto why = pool_.paused(kJobWork, job.id)) {
    job.status = JobStatus::paused;
    job.error = std::move(*why);
  }
  return job;
}

std::string JobService::pause_reason(const std::string& why) const {
  char every[32];
  std::snprintf(every, sizeof every, "%g", options_.storage_retry_s);
  return "paused: no room to store its progress (" + without_server_folders(why, options_.data_dir) +
         "); tries again every " + every + " s";
}

void JobService::note(const std::string& id, const std::string& level, const std::string& text, bool routine) {
  spdlog::log(routine ? spdlog::level::debug : spdlog::level::from_str(level), "job {}: {}", id, text);
  const JobLogLine line{unix_now(), level, without_server_folders(text, options_.data_dir)};
  try {
    store_.log(id, line);
  } catch (const std::exception& e) {
    spdlog::warn("job {}: the line above is not in its log: {}", id, e.what());
    return;
  }
  if (events_.logged) events_.logged(id, line);
}

void JobService::announce(const std::string& id) {
  if (!events_.changed) return;
  if (const auto job = get(id)) events_.changed(*job);
}

void JobService::set_status(const std::string& id, JobStatus status, const std::string& error) {
  store_.set_status(id, status, error);
  announce(id);
}

std::optional<std::string> JobService::weights_file(const std::string& id, const std::string& kind) {
  const std::string path = weights_.path(id, kind);
  if (!store_.get(id) || !std::filesystem::exists(path)) return std::nullopt;
  return path;
}

bool JobService::cancel(const std::string& id) {
  switch (pool_.cancel(kJobWork, id)) {
    case Cancelled::waiting:
      set_status(id, JobStatus::cancelled);
      note(id, "info", "cancelled before it started");
      pool_.left(kJobWork, id);
      return true;
    case Cancelled::stopped:
      return true;
    case Cancelled::not_held:
      break;
  }
  return store_.get(id).has_value();
}

bool JobService::remove(const std::string& id) {
  if (!cancel(id)) return false;
  weights_.remove(id);
  if (!store_.remove(id)) return false;
  if (events_.removed) events_.removed(id);
  return true;
}

std::optional<std::string> JobService::train(const std::string& id, const RunControl& control) {
  try {
    TrainingRun run = restore(id, store_.load(id), *plugins_);
    set_status(id, JobStatus::running);
    note(id, "info", run.iteration() ? printf_text("training from iteration %d", run.iteration() + 1) : "training");
    StoreObserver observer(store_, weights_, [&](const IterationRecord& record, double seconds) {
      if (events_.iteration)
        for (const nlohmann::json& point : store_.curve(id, record.iteration)) events_.iteration(id, point);
      note(id, record.failures ? "warn" : "info", iteration_line(record, run.job().iterations, seconds), !record.failures);
      announce(id);
    });
    const bool finished = run_training(run, *executor_, observer, &control.stop);
    if (!finished && !control.cancelled) return std::nullopt;  // shutdown: resumes on the next start
    if (!finished) executor_->forget(id);
    // Final files first, so that a job marked done or cancelled always has them complete.
    if (run.iteration() > 0) weights_.write_now(run);
    set_status(id, finished ? JobStatus::done : JobStatus::cancelled);
    note(id, "info", printf_text("%s after %d iterations", finished ? "done" : "cancelled", run.iteration()));
  } catch (const StorageFull& e) {
    executor_->forget(id);
    note(id, "warn", std::string("paused, no room to store: ") + e.what());
    return pause_reason(e.what());  // stays unfinished in the database: a retry or a restart resumes it
  } catch (const std::exception& e) {
    executor_->forget(id);
    note(id, "error", std::string("failed: ") + e.what());
    try {
      set_status(id, JobStatus::failed, without_server_folders(e.what(), options_.data_dir));
    } catch (const StorageFull& full) {
      return pause_reason(full.what());  // not even the failure could be stored: try the job again later
    }
  }
  return std::nullopt;
}

}  // namespace locomod
