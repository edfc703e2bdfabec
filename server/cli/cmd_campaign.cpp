// `locomod campaign FILE`: run a campaign's jobs in dependency order on the local worker pool,
// independent jobs side by side; run it again to continue after a stop or a crash.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <thread>

#include "server/campaigns/campaign_runner.h"
#include "server/cli/commands.h"
#include "server/cli/data_path.h"
#include "server/cli/eval_limit_options.h"
#include "server/cli/progress_line.h"
#include "server/cli/stop_signals.h"
#include "server/execution/local_pool.h"

namespace locomod::cli {

namespace {

struct CampaignOptions {
  std::string file;
  std::string out;
  int workers = 0;
  int jobs = 0;
  bool quiet = false;
  EvalLimits eval_limits;
};

/// A line per step change and (unless quiet) per iteration of every running job.
class CampaignPrinter : public CampaignProgress {
 public:
  CampaignPrinter(const Campaign& c, bool quiet) : total_(c.steps.size()), quiet_(quiet) {}

  void step_changed(const CampaignStep& step, StepState state, const std::string& detail) override {
    if (state == StepState::running) started_[step.id] = Clock::now();
    if (state == StepState::done) ++done_;
    std::fprintf(stderr, "campaign: %s %s (%zu/%zu done)%s%s\n", step.id.c_str(), to_string(state), done_, total_,
                 detail.empty() ? "" : ": ", detail.c_str());
  }

  void iteration_done(const CampaignStep& step, const TrainingRun& run, const IterationRecord& r) override {
    if (quiet_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - started_[step.id]).count();
    const int done = r.iteration + 1 - first_iteration(step.id, r.iteration), total = run.job().iterations;
    print_iteration(step.id, r, total, done > 0 ? elapsed / done * (total - r.iteration - 1) : 0);
  }

 private:
  using Clock = std::chrono::steady_clock;
  /// The iteration a step's run began at in this process (a continued run starts past 0).
  int first_iteration(const std::string& id, int iteration) {
    return first_.emplace(id, iteration).first->second;
  }
  size_t total_, done_ = 0;
  bool quiet_;
  std::map<std::string, Clock::time_point> started_;
  std::map<std::string, int> first_;
};

int campaign(const CampaignOptions& o) {
  // Before any thread starts, so that only the waiter below receives Ctrl-C (stop_signals.h).
  static StopSignals signals;
  auto plugins = std::make_shared<const PluginRegistry>(PluginRegistry::load_default());
  const Campaign c = read_campaign_file(o.file, *plugins, o.eval_limits);
  const std::string out = o.out.empty() ? "out/campaigns/" + c.name : o.out;
  LocalPool pool(plugins, o.workers);
  std::fprintf(stderr, "campaign '%s': %zu steps on %d workers -> %s\n", c.name.c_str(), c.steps.size(),
               pool.workers(), out.c_str());
  // Ctrl-C stops the running jobs after their rollouts in flight; their state stays in `out`.
  static std::atomic<bool> stop{false};
  std::thread([] {
    signals.wait();
    std::fprintf(stderr, "campaign: stopping after the rollouts in flight (run again to continue)\n");
    stop = true;
  }).detach();
  CampaignPrinter printer(c, o.quiet);
  const auto states = run_campaign(c, pool, *plugins, {out, o.jobs, o.eval_limits}, printer, &stop);
  int bad = 0;
  for (const CampaignStep& s : c.steps)
    if (states.at(s.id) != StepState::done) ++bad;
  std::fprintf(stderr, "campaign '%s': %zu of %zu steps done; states in %s/campaign.json\n", c.name.c_str(),
               c.steps.size() - bad, c.steps.size(), out.c_str());
  return bad == 0 ? 0 : 1;
}

}  // namespace

void register_campaign(CLI::App& app) {
  auto o = std::make_shared<CampaignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "campaign", "Run a campaign: training jobs, derived weight sets and their dependencies (docs/campaigns.md)");
  cmd->add_option("file", o->file, "Campaign file (JSON, \"format\": \"locomod.campaign\")")
      ->required()
      ->transform(data_file());
  cmd->add_option("--out", o->out, "Output folder: a folder per step (default: out/campaigns/<name>)");
  cmd->add_option("--workers", o->workers, "Worker threads (default: one per core)")->check(CLI::Range(0, 1024));
  cmd->add_option("--jobs", o->jobs, "Training jobs side by side (default: as many as workers)")
      ->check(CLI::Range(0, 256));
  cmd->add_flag("--quiet", o->quiet, "No per-iteration lines, only step changes");
  add_eval_limit_options(cmd, o->eval_limits);
  cmd->callback([o] {
    const int code = campaign(*o);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace locomod::cli
