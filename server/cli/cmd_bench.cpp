// `locomod bench`: how fast MORF walks in simulation, one thread alone and N threads at once.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

#include "core/controller.h"
#include "core/home.h"
#include "core/weight_set_io.h"
#include "server/cli/commands.h"
#include "server/cli/option_checks.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"

namespace locomod::cli {
namespace {

struct BenchArgs {
  std::string robot = sim::kDefaultRobot;
  std::string weights;  // default: weights/<robot>/base.json
  int threads = 2;
  double seconds = 60;
  bool json = false;
};

/// Simulated seconds of walking on flat ground, split into 6 s rollouts as training runs them.
void walk(const sim::RobotModel& robot, const WeightSet& w, double seconds, uint64_t seed) {
  const sim::Scene flat;
  for (double done = 0; done < seconds; done += 6, ++seed) {
    Controller c(w, robot.layout);
    sim::RolloutOptions o;
    o.seconds = std::min(6.0, seconds - done);
    o.seed = seed;
    sim::run_rollout(robot, flat, c, o);
  }
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Wall and CPU seconds of f. CPU time tells whether threads slow each other down even when
/// other processes share the cores and the wall clock cannot.
std::pair<double, double> timed(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), cpu_seconds() - c0};
}

void run(const BenchArgs& a) {
  const sim::RobotModel& robot = sim::robot_model(a.robot);  // load before timing
  // The committed base: what training and evaluation walk with, so the speed is theirs.
  const std::string source =
      a.weights.empty() ? locomod_home() + "/weights/" + robot.config.name + "/base.json" : a.weights;
  const WeightSet w = read_weight_set(source);
  const std::string misfit = layout_mismatch(w, robot.layout);
  if (!misfit.empty()) throw std::runtime_error(source + ": " + misfit);
  const auto [single, single_cpu] = timed([&] { walk(robot, w, a.seconds, 1); });
  const auto [parallel, parallel_cpu] = timed([&] {
    std::vector<std::thread> pool;
    for (int t = 0; t < a.threads; ++t) pool.emplace_back([&, t] { walk(robot, w, a.seconds, 1 + 1000 * t); });
    for (std::thread& t : pool) t.join();
  });
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double rtf_single = a.seconds / single;
  const double rtf_total = a.seconds * a.threads / parallel;
  const double steps_per_s = a.seconds * robot.config.physics.rate_hz / single;
  const double rss_mb = usage.ru_maxrss / 1024.0;
  const double cpu_single = a.seconds / single_cpu;
  const double cpu_parallel = a.seconds * a.threads / parallel_cpu;
  if (a.json) {
    std::printf(
        "{\"rtf_single\": %.2f, \"rtf_total\": %.2f, \"threads\": %d, \"physics_steps_per_s\": %.0f, "
        "\"physics_rate_hz\": %.0f, \"seconds\": %.1f, \"peak_rss_mb\": %.1f, "
        "\"sim_s_per_cpu_s_single\": %.2f, \"sim_s_per_cpu_s_threads\": %.2f}\n",
        rtf_single, rtf_total, a.threads, steps_per_s, robot.config.physics.rate_hz, a.seconds, rss_mb, cpu_single,
        cpu_parallel);
    return;
  }
  std::printf("robot %s, weights: %s; %.0f s walking per thread at %.0f Hz physics\n", robot.config.name.c_str(),
              without_folder(source, locomod_home()).c_str(), a.seconds, robot.config.physics.rate_hz);
  std::printf("1 thread: %.1f simulated s per wall s (%.0f physics steps/s)\n", rtf_single, steps_per_s);
  std::printf("%d threads: %.1f simulated s per wall s in total (%.2fx one thread)\n", a.threads, rtf_total,
              rtf_total / rtf_single);
  std::printf("per CPU second: %.1f simulated s alone, %.1f with %d threads\n", cpu_single, cpu_parallel, a.threads);
  std::printf("peak memory: %.1f MB\n", rss_mb);
}

}  // namespace

void register_bench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Measure simulation speed: a robot walking its learned base on flat ground");
  cmd->add_option("--robot", args->robot, "Robot name (robots/NAME.json) or robot file (default morf)");
  cmd->add_option("--weights", args->weights, "Base weight set to walk with (default weights/ROBOT/base.json)");
  cmd->add_option("--threads", args->threads, "Threads run together in the second measurement (default 2)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--seconds", args->seconds, "Simulated seconds per thread (default 60)")->check(positive_up_to(3600));
  cmd->add_flag("--json", args->json, "Print rtf_single, rtf_total, threads, physics_steps_per_s, peak_rss_mb as JSON");
  cmd->callback([args] { run(*args); });
}

}  // namespace locomod::cli
