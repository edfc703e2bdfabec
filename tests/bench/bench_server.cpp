// Benchmark of the job server (not a test: its numbers depend on the machine and its load).
// Per-iteration overhead outside the rollouts (dispatch, collection, update, commit) with the
// local pool and through Redis, and the rollout throughput of two workers against one.
//   bench_server [--redis redis://127.0.0.1:6390] [--iterations 40]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numeric>
#include <sstream>

#include <spdlog/spdlog.h>

#include "../server/process_support.h"
#include "../server/server_test_support.h"
#include "server/cluster/redis_executor.h"
#include "server/execution/local_pool.h"
#include "server/jobs/job_service.h"

using namespace locomod;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Times every run() of the executor it wraps.
class TimingExecutor : public Executor {
 public:
  explicit TimingExecutor(std::shared_ptr<Executor> inner) : inner_(std::move(inner)) {}
  std::vector<RolloutOutcome> run(const std::string& id, const RolloutJob& job, const std::vector<RolloutTask>& tasks,
                                  const std::atomic<bool>* abandon) override {
    const Clock::time_point start = Clock::now();
    std::vector<RolloutOutcome> out = inner_->run(id, job, tasks, abandon);
    run_seconds.push_back(seconds_since(start));
    return out;
  }
  void forget(const std::string& id) override { inner_->forget(id); }
  int workers() const override { return inner_->workers(); }
  std::vector<double> run_seconds;

 private:
  std::shared_ptr<Executor> inner_;
};

std::string job_text(int iterations, int rollouts, double seconds) {
  char buf[160];
  std::snprintf(buf, sizeof buf, R"({"behaviour": "base", "iterations": %d, "rollouts": %d, "rollout_seconds": %g})",
                iterations, rollouts, seconds);
  return buf;
}

/// Mean seconds of executor.run() for K tasks that cost nothing: tasks without weights, which
/// TrainingContext turns into a failed outcome at once. What is left is dispatch and collection.
double dispatch_seconds(Executor& executor, const TrainingJob& job, int repeats) {
  TrainingRun run("dispatch-" + std::to_string(std::rand()), job);
  std::vector<RolloutTask> tasks = run.tasks();
  for (RolloutTask& t : tasks) t.weights.clear();
  executor.run(run.id(), job, tasks, nullptr);  // builds the job's context once
  const Clock::time_point start = Clock::now();
  for (int i = 0; i < repeats; ++i) {
    for (RolloutTask& t : tasks) t.iteration = i + 1;  // fresh result keys every time
    if (executor.run(run.id(), job, tasks, nullptr).size() != tasks.size()) throw std::runtime_error("lost tasks");
  }
  const double s = seconds_since(start) / repeats;
  executor.forget(run.id());
  return s;
}

/// CPU seconds (user + system) a process has used so far, from /proc/<pid>/stat.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  std::istringstream fields(text.substr(text.rfind(')') + 2));  // after "pid (comm) "
  std::string f;
  double ticks = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i)
    if (i >= 14) ticks += std::stod(f);  // utime, stime
  return ticks / sysconf(_SC_CLK_TCK);
}

double cpu_of(const std::vector<pid_t>& pids) {
  double s = 0;
  for (pid_t p : pids) s += cpu_seconds(p);
  return s;
}

struct Trained {
  double wall = 0;                   // submit to done
  double cpu = 0;                    // CPU seconds of the rollout processes meanwhile
  std::vector<double> iteration_s;   // per iteration, from the job's curve
  std::vector<double> executor_s;    // time inside executor.run per iteration
};

/// Trains `job` to the end; `cpu_pids` are the processes whose CPU time counts as rollout work.
Trained train(const std::string& tag, std::shared_ptr<Executor> executor, const std::string& job,
              const std::vector<pid_t>& cpu_pids = {getpid()}) {
  test::TempDir dir(tag);
  auto timing = std::make_shared<TimingExecutor>(std::move(executor));
  JobServiceOptions o;
  o.data_dir = dir.path();
  Trained t;
  JobService service(o, test::plugins(), timing);
  const double cpu_start = cpu_of(cpu_pids);
  const Clock::time_point start = Clock::now();
  const std::string id = service.submit(nlohmann::json::parse(job));
  // Coarse polling: on a machine the workers fill, a tighter loop takes CPU from them.
  while (!is_final(service.get(id)->status)) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  t.wall = seconds_since(start);
  t.cpu = cpu_of(cpu_pids) - cpu_start;
  if (service.get(id)->status != JobStatus::done) throw std::runtime_error(tag + ": job " + service.get(id)->error);
  for (const auto& row : service.curve(id)) t.iteration_s.push_back(row["seconds"]);
  t.executor_s = timing->run_seconds;
  return t;
}

/// Mean over iterations 1.. (iteration 0 also builds the rollout context).
double mean_after_first(const std::vector<double>& v) {
  return std::accumulate(v.begin() + 1, v.end(), 0.0) / (v.size() - 1);
}

/// Overhead per iteration: dispatch + collection (zero-cost tasks) and ask/update/commit (the
/// part of a real iteration outside executor.run, iteration 0 left out: it builds the context).
void report_overhead(const char* what, Executor& executor, const std::shared_ptr<Executor>& shared,
                     const TrainingJob& job, const std::string& job_text_, int repeats) {
  const double dispatch = dispatch_seconds(executor, job, repeats);
  const Trained t = train(std::string("bench-") + what, shared, job_text_);
  const double outside = mean_after_first(t.iteration_s) - mean_after_first(t.executor_s);
  std::printf("%s: dispatch+collection %.3f ms (mean of %d x %d zero-cost tasks) + ask/update/commit %.3f ms "
              "(mean of %zu iterations) = overhead %.3f ms per iteration\n",
              what, dispatch * 1e3, repeats, job.rollouts, outside * 1e3, t.iteration_s.size() - 1,
              (dispatch + outside) * 1e3);
}

/// Wall throughput of two workers against one, and rollouts per CPU second of the workers: when
/// the latter stays put, the workers do not get in each other's way and the wall ratio is set
/// by how many cores are free.
void report_throughput(const char* what, const char* unit, const Trained& one, const Trained& two, int rollouts) {
  std::printf("%s throughput (%d rollouts of 6 s): 1 %s %.1f rollouts/s, 2 %ss %.1f rollouts/s -> %.2fx wall; "
              "per CPU second %.1f and %.1f rollouts\n",
              what, rollouts, unit, rollouts / one.wall, unit, rollouts / two.wall, one.wall / two.wall,
              rollouts / one.cpu, rollouts / two.cpu);
}

std::unique_ptr<test::Child> start_worker(const std::string& url, const std::string& name, const std::string& log) {
  return std::make_unique<test::Child>(std::vector<std::string>{"worker", "--redis", url, "--name", name}, log);
}

void wait_for_workers(RedisExecutor& executor, int n) {
  if (!test::eventually([&] { return executor.workers() >= n; }))
    throw std::runtime_error("workers did not come up");
}

}  // namespace

int main(int argc, char** argv) {
  std::string redis = test::test_redis_url();
  int iterations = 40;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--redis")) redis = argv[i + 1];
    if (!std::strcmp(argv[i], "--iterations")) iterations = std::atoi(argv[i + 1]);
  }
  spdlog::set_level(spdlog::level::warn);
  const int K = 8;
  const std::string overhead_job = job_text(iterations, K, 0.25);
  const TrainingJob parsed = parse_job(nlohmann::json::parse(overhead_job), "bench", *test::plugins(), {});
  {
    auto pool = std::make_shared<LocalPool>(test::plugins(), 1);
    report_overhead("local pool", *pool, pool, parsed, overhead_job, 200);
  }
  // The shape of the base job (K rollouts of 6 s), long enough that the first iteration, which
  // also builds each worker's rollout context, does not dominate.
  const int throughput_iterations = 20;
  const std::string throughput_job = job_text(throughput_iterations, K, 6.0);
  report_throughput("local pool", "thread", train("bench-l1", std::make_shared<LocalPool>(test::plugins(), 1), throughput_job),
                    train("bench-l2", std::make_shared<LocalPool>(test::plugins(), 2), throughput_job),
                    throughput_iterations * K);

  const std::string url = redis.empty() ? "" : redis + "/15";
  if (url.empty()) {
    std::printf("redis: skipped (pass --redis redis://HOST:PORT or set LOCOMOD_TEST_REDIS_URL)\n");
    return 0;
  }
  RedisConnection(url).command({"FLUSHDB"});
  test::TempDir logs("bench-logs");
  auto executor = std::make_shared<RedisExecutor>(url);
  const auto first = start_worker(url, "bench-1", logs.path() + "/w1.log");
  wait_for_workers(*executor, 1);
  report_overhead("redis, 1 worker", *executor, executor, parsed, overhead_job, 200);
  const Trained r1 = train("bench-r1", executor, throughput_job, {first->pid()});
  const auto second = start_worker(url, "bench-2", logs.path() + "/w2.log");
  wait_for_workers(*executor, 2);
  const Trained r2 = train("bench-r2", executor, throughput_job, {first->pid(), second->pid()});
  report_throughput("redis", "worker", r1, r2, throughput_iterations * K);
  return 0;
}
