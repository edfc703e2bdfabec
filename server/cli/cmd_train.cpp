// `locomod train JOB.json`: learn one behaviour with PI^BB on the local worker pool.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/atomic_file.h"
#include "core/learning_curve.h"
#include "server/cli/commands.h"
#include "server/cli/data_path.h"
#include "server/cli/progress_line.h"
#include "server/execution/local_pool.h"
#include "server/execution/rollout_task.h"
#include "server/training/run_directory.h"
#include "server/training/training_loop.h"

namespace locomod::cli {

namespace {

struct TrainOptions {
  std::string job_file;
  std::string robot;  // replaces the job's robot when given
  int runs = 1;
  int workers = 0;
  std::string out;
  bool quiet = false;
};

/// Files of the run plus one progress line per iteration on stderr.
class ProgressPrinter : public TrainingObserver {
 public:
  ProgressPrinter(RunDirectory& dir, std::string label, bool quiet)
      : dir_(dir), label_(std::move(label)), quiet_(quiet), start_(Clock::now()) {}

  void iteration_done(const TrainingRun& run, const IterationRecord& r) override {
    dir_.iteration_done(run, r);
    curve.push_back(r.mean);
    if (quiet_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const int done = r.iteration + 1, total = run.job().iterations;
    print_iteration(label_, r, total, elapsed / done * (total - done));
  }

  std::vector<double> curve;

 private:
  using Clock = std::chrono::steady_clock;
  RunDirectory& dir_;
  std::string label_;
  bool quiet_;
  Clock::time_point start_;
};

/// Seed of run r of a --runs N batch: run 0 keeps the job's own seed.
uint64_t run_seed(uint64_t job_seed, int r) { return r == 0 ? job_seed : rollout_seed(job_seed, -1, r); }

void write_summary(const std::string& out, const std::vector<std::vector<double>>& curves,
                   const std::vector<uint64_t>& seeds) {
  const CurveBand band = mean_and_sd(curves);
  std::string csv = "iteration,reward_mean,reward_sd\n";
  char buf[96];
  for (size_t i = 0; i < band.mean.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu,%.9g,%.9g\n", i, band.mean[i], band.sd[i]);
    csv += buf;
  }
  write_file_atomically(out + "/summary.csv", csv);
  nlohmann::json runs = nlohmann::json::array();
  std::vector<int> conv;
  for (size_t r = 0; r < curves.size(); ++r) {
    conv.push_back(iterations_to_fraction(curves[r]));
    runs.push_back({{"run", r + 1}, {"seed", seeds[r]}, {"iterations_to_90pct", conv.back()},
                    {"final_mean_reward", curves[r].empty() ? 0.0 : curves[r].back()}});
  }
  std::vector<int> sorted = conv;
  std::sort(sorted.begin(), sorted.end());
  const nlohmann::json summary = {{"runs", runs}, {"median_iterations_to_90pct", sorted[sorted.size() / 2]}};
  write_file_atomically(out + "/summary.json", summary.dump(2) + "\n");
  std::fprintf(stderr, "summary: %s/summary.csv, median iterations to 90%% of the final improvement: %d\n",
               out.c_str(), sorted[sorted.size() / 2]);
}

void train(const TrainOptions& o) {
  auto plugins = std::make_shared<const PluginRegistry>(PluginRegistry::load_default());
  const TrainingJob job = read_job_file(o.job_file, *plugins, o.robot);
  const std::string out = o.out.empty() ? "out/" + job.name : o.out;
  LocalPool pool(plugins, o.workers);
  std::fprintf(stderr, "training '%s' (%s): %d iterations x %d rollouts x %.1f s on %d workers -> %s\n",
               job.name.c_str(), job.behaviour.c_str(), job.iterations, job.rollouts, job.rollout_seconds,
               pool.workers(), out.c_str());
  for (const auto& [field, file] : job.sources) std::fprintf(stderr, "  %s: %s\n", field.c_str(), file.c_str());
  std::vector<std::vector<double>> curves;
  std::vector<uint64_t> seeds;
  for (int r = 0; r < o.runs; ++r) {
    TrainingJob run_job = job;
    run_job.seed = run_seed(job.seed, r);
    if (o.runs > 1) run_job.name = job.name + "-run" + std::to_string(r + 1);
    const std::string folder = o.runs == 1 ? out : out + "/run_" + std::to_string(r + 1);
    RunDirectory dir(folder, run_job);
    ProgressPrinter progress(dir, o.runs == 1 ? job.name : job.name + " run " + std::to_string(r + 1), o.quiet);
    TrainingRun run(run_job.name, run_job);
    run_training(run, pool, progress);
    curves.push_back(progress.curve);
    seeds.push_back(run_job.seed);
    std::fprintf(stderr, "done: %s/best_mean.json (mean reward %.4f at iteration %d), %s/latest.json\n",
                 folder.c_str(), run.best_mean().provenance.reward, run.best_mean().provenance.iteration,
                 folder.c_str());
    if (const std::optional<WeightSet> held = run.best_holdout())
      std::fprintf(stderr, "      %s/best_holdout.json (held-out mean reward %.4f at iteration %d)\n", folder.c_str(),
                   held->provenance.reward, held->provenance.iteration);
    if (const std::string kept = kept_weight_set(run_job); kept != "best_mean")
      std::fprintf(stderr, "      the set that stands for this job (a campaign's @step, job:<id>): %s/%s.json\n",
                   folder.c_str(), kept.c_str());
  }
  if (o.runs > 1) write_summary(out, curves, seeds);
}

}  // namespace

void register_train(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand("train", "Learn a behaviour with PI^BB: base controller or a module on top of it");
  cmd->add_option("job", o->job_file, "Job file (JSON): {\"behaviour\": \"base\"} is the smallest; see docs/training.md")
      ->required()
      ->transform(data_file());
  cmd->add_option("--runs", o->runs, "Independent runs with derived seeds (run 1 keeps the job's seed)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--workers", o->workers, "Worker threads (default: one per core)")->check(CLI::Range(0, 1024));
  cmd->add_option("--out", o->out, "Output folder (default: out/<job name>)");
  cmd->add_option("--robot", o->robot, "Robot name (robots/NAME.json) or robot file, instead of the job's \"robot\"");
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { train(*o); });
}

}  // namespace locomod::cli
