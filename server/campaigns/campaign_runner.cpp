#include "server/campaigns/campaign_runner.h"

#include <algorithm>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/atomic_file.h"
#include "core/json_intake.h"
#include "core/weight_set_io.h"
#include "server/evaluation/evaluation_learning.h"
#include "server/evaluation/evaluation_output.h"
#include "server/evaluation/evaluation_runner.h"
#include "server/training/run_directory.h"

namespace locomod {

namespace fs = std::filesystem;

namespace {

/// Steps that need `id`, directly or through others, plus one: how much waits on it.
int chain_length(const Campaign& c, const std::string& id, std::map<std::string, int>& memo) {
  if (auto it = memo.find(id); it != memo.end()) return it->second;
  int longest = 0;
  for (const CampaignStep& s : c.steps)
    if (std::count(s.after.begin(), s.after.end(), id)) longest = std::max(longest, chain_length(c, s.id, memo));
  return memo[id] = longest + 1;
}

/// Writes the run folder and tells the campaign's progress of every iteration.
class StepObserver : public TrainingObserver {
 public:
  StepObserver(RunDirectory& dir, const CampaignStep& step, CampaignProgress& progress, std::mutex& mutex)
      : dir_(dir), step_(step), progress_(progress), mutex_(mutex) {}
  void iteration_done(const TrainingRun& run, const IterationRecord& record) override {
    dir_.iteration_done(run, record);
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.iteration_done(step_, run, record);
  }

 private:
  RunDirectory& dir_;
  const CampaignStep& step_;
  CampaignProgress& progress_;
  std::mutex& mutex_;
};

class Run {
 public:
  Run(const Campaign& c, Executor& e, const PluginRegistry& p, const CampaignRunOptions& o, CampaignProgress& pr,
      const std::atomic<bool>* stop)
      : campaign_(c), executor_(e), plugins_(p), options_(o), progress_(pr), stop_(stop) {
    for (const CampaignStep& s : c.steps) state_[s.id] = StepState::waiting;
  }

  std::map<std::string, StepState> go() {
    fs::create_directories(options_.out);
    const size_t max_jobs = static_cast<size_t>(options_.max_jobs > 0 ? options_.max_jobs : std::max(1, executor_.workers()));
    std::map<std::string, int> memo;
    std::vector<const CampaignStep*> order;
    for (const CampaignStep& s : campaign_.steps) order.push_back(&s);
    std::stable_sort(order.begin(), order.end(), [&](const CampaignStep* a, const CampaignStep* b) {
      return chain_length(campaign_, a->id, memo) > chain_length(campaign_, b->id, memo);
    });
    std::vector<std::thread> threads;
    std::unique_lock<std::mutex> lock(mutex_);
    write_status();
    for (;;) {
      bool started = false;
      for (const CampaignStep* s : order) {
        if (state_[s->id] != StepState::waiting || stopping()) continue;
        if (std::any_of(s->after.begin(), s->after.end(), [&](const std::string& a) {
              return state_[a] == StepState::failed || state_[a] == StepState::skipped;
            })) {
          set(*s, StepState::skipped, "a step it needs failed");
          started = true;
          continue;
        }
        const bool ready = std::all_of(s->after.begin(), s->after.end(),
                                       [&](const std::string& a) { return state_[a] == StepState::done; });
        if (!ready || (s->kind == StepKind::job && running_jobs_ >= max_jobs)) continue;
        if (s->kind == StepKind::job) ++running_jobs_;
        set(*s, StepState::running, "");
        threads.emplace_back([this, s] { run_step(*s); });
        started = true;
      }
      const bool busy = std::any_of(state_.begin(), state_.end(), [](const auto& kv) { return kv.second == StepState::running; });
      if (!busy && !started) break;
      if (!started) changed_.wait_for(lock, std::chrono::milliseconds(200));
    }
    for (auto& [id, st] : state_)
      if (st == StepState::waiting) st = StepState::stopped;
    write_status();
    lock.unlock();
    for (std::thread& t : threads) t.join();
    return state_;
  }

 private:
  bool stopping() const { return stop_ && stop_->load(); }

  /// Call with mutex_ held.
  void set(const CampaignStep& s, StepState st, const std::string& detail) {
    state_[s.id] = st;
    progress_.step_changed(s, st, detail);
    write_status();
    changed_.notify_all();
  }

  void write_status() {
    nlohmann::json steps = nlohmann::json::array();
    for (const CampaignStep& s : campaign_.steps)
      steps.push_back({{"id", s.id}, {"kind", to_string(s.kind)}, {"state", to_string(state_[s.id])}, {"after", s.after},
                       {"output", step_output_file(options_.out, s)}});
    write_file_atomically(options_.out + "/campaign.json",
                          nlohmann::json({{"name", campaign_.name}, {"steps", steps}}).dump(2) + "\n");
  }

  nlohmann::json output_of(const std::string& id) const {
    return read_json_file(step_output_file(options_.out, *campaign_.find(id)));
  }

  void run_step(const CampaignStep& s) {
    StepState result = StepState::done;
    std::string detail;
    try {
      const std::string folder = options_.out + "/" + s.id;
      fs::create_directories(folder);
      if (s.kind == StepKind::eval) {
        evaluate(s, folder);
      } else {
        const nlohmann::json resolved = resolve_step(s, [&](const std::string& id) { return output_of(id); });
        if (s.kind == StepKind::derive) write_weight_set(step_output_file(options_.out, s), derive_weights(s, resolved));
        else result = train(s, resolved, folder, detail);
      }
    } catch (const std::exception& e) {
      result = StepState::failed;
      detail = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (s.kind == StepKind::job) --running_jobs_;
    set(s, result, detail);
  }

  /// Runs the plan as `locomod eval` does, "@step" naming that step's output file.
  void evaluate(const CampaignStep& s, const std::string& folder) {
    const nlohmann::json plan_json = resolve_step(s, [&](const std::string& id) {
      return fs::absolute(step_output_file(options_.out, *campaign_.find(id))).string();
    });
    const std::string origin = "step '" + s.id + "'";
    const EvalPlan plan = parse_eval_plan(plan_json, origin, s.paths.folders.front(), options_.eval_limits);
    const EvalPlan written = parse_eval_plan(plan_json, origin, names_as_written(), options_.eval_limits);
    const std::vector<EvalRollout> rollouts = run_evaluation(plan, executor_);
    write_evaluation_report(folder, written, rollouts, plan_learning(plan, written), [](const std::string&) {},
                            options_.eval_limits.recording_bytes);
  }

  StepState train(const CampaignStep& s, const nlohmann::json& resolved, const std::string& folder, std::string& detail) {
    const TrainingJob job = parse_job(resolved, "step '" + s.id + "'", plugins_, s.paths);
    // A folder holding this very job continues it; any other job there starts over.
    std::optional<TrainingRun> run;
    const std::string job_file = folder + "/job.json", state_file = folder + "/state.json";
    if (fs::exists(job_file) && fs::exists(state_file) && read_json_file(job_file) == to_json(job))
      run = TrainingRun::resume(s.id, job, read_json_file(state_file));
    else run.emplace(s.id, job);
    if (run->finished()) {
      detail = "already done in " + folder;
      return StepState::done;
    }
    if (run->iteration() > 0) detail = "continues at iteration " + std::to_string(run->iteration());
    RunDirectory dir(folder, job, run->iteration());
    StepObserver observer(dir, s, progress_, mutex_);
    if (!run_training(*run, executor_, observer, stop_)) {
      detail = "stopped at iteration " + std::to_string(run->iteration()) + "; run again to continue";
      return StepState::stopped;
    }
    return StepState::done;
  }

  const Campaign& campaign_;
  Executor& executor_;
  const PluginRegistry& plugins_;
  const CampaignRunOptions& options_;
  CampaignProgress& progress_;
  const std::atomic<bool>* stop_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, StepState> state_;
  size_t running_jobs_ = 0;
};

}  // namespace

const char* to_string(StepState s) {
  switch (s) {
    case StepState::waiting: return "waiting";
    case StepState::running: return "running";
    case StepState::done: return "done";
    case StepState::failed: return "failed";
    case StepState::skipped: return "skipped";
    case StepState::stopped: return "stopped";
  }
  return "?";
}

std::string step_output_file(const std::string& out, const CampaignStep& step) {
  const std::string file = step.kind == StepKind::job      ? step_weights_kind(step) + ".json"
                           : step.kind == StepKind::derive ? "weights.json"
                                                           : "report.json";
  return out + "/" + step.id + "/" + file;
}

std::map<std::string, StepState> run_campaign(const Campaign& campaign, Executor& executor,
                                              const PluginRegistry& plugins, const CampaignRunOptions& options,
                                              CampaignProgress& progress, const std::atomic<bool>* stop) {
  return Run(campaign, executor, plugins, options, progress, stop).go();
}

}  // namespace locomod
