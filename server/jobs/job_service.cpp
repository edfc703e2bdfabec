#include "server/jobs/job_service.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include <spdlog/spdlog.h>

#include "core/json_intake.h"

#include "core/home.h"
#include "server/execution/rollout_task.h"
#include "server/jobs/storage_full.h"
#include "server/training/training_loop.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace locomod {

namespace {

/// Commits each finished iteration, queues its weight files, then calls `committed` with the
/// iteration's number.
class StoreObserver : public TrainingObserver {
 public:
  StoreObserver(JobStore& store, WeightFiles& weights, std::function<void(int)> committed)
      : store_(store), weights_(weights), committed_(std::move(committed)), last_(Clock::now()) {}

  void iteration_done(const TrainingRun& run, const IterationRecord& record) override {
    const Clock::time_point now = Clock::now();
    store_.commit_iteration(run_progress(run), record, std::chrono::duration<double>(now - last_).count());
    weights_.write_later(run);
    last_ = now;
    committed_(record.iteration);
  }

 private:
  using Clock = std::chrono::steady_clock;
  JobStore& store_;
  WeightFiles& weights_;
  std::function<void(int)> committed_;
  Clock::time_point last_;
};

std::string database_in(const std::string& data_dir) {
  std::filesystem::create_directories(data_dir);
  return data_dir + "/locomod.db";
}

/// A submitted job names its scene, never a path: workers on other hosts resolve the name in
/// their own LOCOMOD_HOME, and a request must not make the server read files outside it.
void check_scene(const TrainingJob& job, const std::string& origin) {
  if (!is_scene_name(job.scene))
    throw JobError(origin, {"field 'scene': expected a scene name from environments/ (no paths here), got '" +
                                printable(job.scene) + "'"});
  try {
    sim::load_scene(job.scene, rollout_scene_params(job, 0), sim::robot_model(job.robot).scene_variables());
  } catch (const std::exception& e) {
    throw JobError(origin, {"field 'scene': " + without_folder(e.what(), locomod_home())});
  }
}

TrainingRun restore(const std::string& id, const StoredJob& stored, const PluginRegistry& plugins) {
  TrainingJob job = training_job_from_json(stored.job, plugins);
  if (stored.state.is_null()) return TrainingRun(id, std::move(job));
  return TrainingRun::resume(id, std::move(job), stored.state);
}

}  // namespace

JobService::JobService(JobServiceOptions options, std::shared_ptr<const PluginRegistry> plugins,
                       std::shared_ptr<Executor> executor, JobEvents events)
    : options_(std::move(options)),
      plugins_(std::move(plugins)),
      executor_(std::move(executor)),
      events_(std::move(events)),
      store_(database_in(options_.data_dir), options_.durable),
      weights_(options_.data_dir + "/weights") {
  for (const std::string& id : store_.unfinished()) {
    // The files may lag the database by the iteration that was being written at the crash.
    try {
      const StoredJob stored = store_.load(id);
      if (!stored.state.is_null()) weights_.write_now(restore(id, stored, *plugins_));
      queue_.push_back(id);
      spdlog::info("job {}: resuming", id);
    } catch (const StorageFull& e) {
      queue_.push_back(id);  // the files follow once there is room: the job pauses until then
      spdlog::warn("job {}: resuming without its weight files: {}", id, e.what());
    } catch (const std::exception& e) {
      set_status(id, JobStatus::failed, "cannot resume: " + without_server_folders(e.what(), options_.data_dir));
    }
  }
  for (int i = 0; i < std::max(1, options_.max_running); ++i) runners_.emplace_back([this] { runner(); });
}

JobService::~JobService() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    for (auto& [id, active] : active_) active->stop = true;
  }
  wake_.notify_all();
  for (std::thread& t : runners_) t.join();
}

bool is_job_id(const std::string& s) {
  const auto hex = [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); };
  return s.size() == 16 && std::all_of(s.begin(), s.end(), hex);
}

std::string without_server_folders(const std::string& message, const std::string& data_dir) {
  return without_folder(without_folder(message, data_dir), locomod_home());  // the data folder may lie in the tree
}

std::string new_job_id() {
  static thread_local std::mt19937_64 rng(std::random_device{}());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(rng()));
  return buf;
}

std::string JobService::submit(const nlohmann::json& job_file, const std::string& given_id) {
  if (!given_id.empty() && !is_job_id(given_id)) throw std::invalid_argument("not a job id: " + given_id);
  if (!given_id.empty() && store_.get(given_id)) return given_id;
  const std::string origin = "submitted job";
  TrainingJob job;
  try {
    job = parse_job(job_file, origin, *plugins_, JobPaths{{locomod_home()}, true, options_.data_dir});
    check_scene(job, origin);
  } catch (const JobError&) {
    throw;
  } catch (const std::exception& e) {
    throw JobError(origin, {e.what()});
  }
  const std::string id = given_id.empty() ? new_job_id() : given_id;
  store_.create(id, job, job_file);
  announce(id);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(id);
  }
  wake_.notify_one();
  return id;
}

std::optional<nlohmann::json> JobService::definition(const std::string& id) {
  try {
    const StoredJob stored = store_.load(id);
    return nlohmann::json{{"job", stored.job}, {"submitted", stored.submitted}};
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // JobStore::load's answer for no such job
  }
}

std::vector<JobSummary> JobService::list() {
  std::vector<JobSummary> out = store_.list();
  for (JobSummary& j : out) j = shown(std::move(j));
  return out;
}

std::optional<JobSummary> JobService::get(const std::string& id) {
  auto job = store_.get(id);
  if (job) job = shown(std::move(*job));
  return job;
}

JobSummary JobService::shown(JobSummary job) {
  std::lock_guard<std::mutex> lock(paused_mutex_);
  if (const auto it = paused_.find(job.id); it != paused_.end()) {
    job.status = JobStatus::paused;
    job.error = it->second.reason;
  }
  return job;
}

void JobService::pause(const std::string& id, const std::string& why) {
  char every[32];
  std::snprintf(every, sizeof every, "%g", options_.storage_retry_s);
  {
    std::lock_guard<std::mutex> lock(paused_mutex_);
    paused_[id] = {"paused: no room to store its progress (" + without_server_folders(why, options_.data_dir) +
                       "); tries again every " + every + " s",
                   std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(options_.storage_retry_s))};
  }
  spdlog::warn("job {}: paused, no room to store: {}", id, why);
  announce(id);
  wake_.notify_all();  // a runner waits for the retry
}

std::optional<std::chrono::steady_clock::time_point> JobService::requeue_due() {
  std::lock_guard<std::mutex> lock(paused_mutex_);
  std::optional<std::chrono::steady_clock::time_point> next;
  const auto now = std::chrono::steady_clock::now();
  for (auto it = paused_.begin(); it != paused_.end();) {
    // Only once no runner has it: a job pauses from inside train().
    if (it->second.retry <= now && !active_.count(it->first)) {
      queue_.push_back(it->first);
      it = paused_.erase(it);
      continue;
    }
    if (!next || it->second.retry < *next) next = it->second.retry;
    ++it;
  }
  return next;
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
  std::unique_lock<std::mutex> lock(mutex_);
  const auto queued = std::find(queue_.begin(), queue_.end(), id);
  bool was_paused = false;
  {
    std::lock_guard<std::mutex> p(paused_mutex_);
    was_paused = paused_.erase(id) > 0;
  }
  if (queued != queue_.end() || (was_paused && !active_.count(id))) {
    if (queued != queue_.end()) queue_.erase(queued);
    set_status(id, JobStatus::cancelled);
    return true;
  }
  const auto it = active_.find(id);
  if (it != active_.end()) {
    it->second->cancelled = true;
    it->second->stop = true;
    finished_.wait(lock, [&] { return !active_.count(id); });
    std::unique_lock<std::mutex> p(paused_mutex_);
    if (paused_.erase(id) > 0 || was_paused) {  // it paused on its way out: the cancel still holds
      p.unlock();
      set_status(id, JobStatus::cancelled);
    }
    return true;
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

void JobService::runner() {
  for (;;) {
    std::string id;
    std::shared_ptr<Active> active = std::make_shared<Active>();
    {
      std::unique_lock<std::mutex> lock(mutex_);
      for (;;) {
        const auto next_retry = requeue_due();
        if (stopping_) return;
        if (!queue_.empty()) break;
        if (next_retry) wake_.wait_until(lock, *next_retry);
        else wake_.wait(lock);
      }
      id = queue_.front();
      queue_.pop_front();
      active_[id] = active;
    }
    train(id, *active);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      active_.erase(id);
    }
    finished_.notify_all();
  }
}

void JobService::train(const std::string& id, Active& active) {
  try {
    TrainingRun run = restore(id, store_.load(id), *plugins_);
    set_status(id, JobStatus::running);
    StoreObserver observer(store_, weights_, [&](int iteration) {
      if (events_.iteration)
        for (const nlohmann::json& point : store_.curve(id, iteration)) events_.iteration(id, point);
      announce(id);
    });
    const bool finished = run_training(run, *executor_, observer, &active.stop);
    if (!finished && !active.cancelled) return;  // shutdown: resumes on the next start
    if (!finished) executor_->forget(id);
    // Final files first, so that a job marked done or cancelled always has them complete.
    if (run.iteration() > 0) weights_.write_now(run);
    set_status(id, finished ? JobStatus::done : JobStatus::cancelled);
    spdlog::info("job {}: {} after {} iterations", id, finished ? "done" : "cancelled", run.iteration());
  } catch (const StorageFull& e) {
    executor_->forget(id);
    pause(id, e.what());  // stays unfinished in the database: a retry or a restart resumes it
  } catch (const std::exception& e) {
    executor_->forget(id);
    spdlog::error("job {}: failed: {}", id, e.what());
    try {
      set_status(id, JobStatus::failed, without_server_folders(e.what(), options_.data_dir));
    } catch (const StorageFull& full) {
      pause(id, full.what());  // not even the failure could be stored: try the job again later
    }
  }
}

}  // namespace locomod
