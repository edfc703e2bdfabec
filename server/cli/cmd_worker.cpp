// `locomod worker --redis URL`: runs rollouts for a server started with --redis, on any host.
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "server/cli/commands.h"
#include "server/cli/option_checks.h"
#include "server/cli/stop_signals.h"
#include "server/cluster/redis_worker.h"

namespace locomod::cli {

namespace {

struct WorkerOptions {
  std::string redis = "redis://127.0.0.1:6379";
  int threads = 1;
  std::string name;
  double claim_after = 60;
};

std::string default_name() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(getpid());
}

void work(const WorkerOptions& o) {
  const StopSignals signals;

  auto plugins = std::make_shared<const PluginRegistry>(PluginRegistry::load_default());
  ContextRunner runner(plugins);
  std::atomic<bool> stop{false};
  const std::string name = o.name.empty() ? default_name() : o.name;
  // Connect every thread first, so that a bad URL fails before anything runs.
  std::vector<RedisWorkerOptions> options;
  std::vector<std::unique_ptr<RedisWorker>> workers;
  for (int i = 0; i < o.threads; ++i) {
    RedisWorkerOptions wo;
    wo.url = o.redis;
    wo.name = o.threads == 1 ? name : name + "-" + std::to_string(i + 1);
    wo.claim_after_ms = static_cast<int>(o.claim_after * 1000);
    options.push_back(wo);
    workers.push_back(std::make_unique<RedisWorker>(wo, runner));
  }
  spdlog::info("locomod worker {}: {} thread(s) serving {}", name, o.threads, o.redis);
  std::atomic<long> rollouts{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < o.threads; ++i)
    threads.emplace_back([&, i] {
      std::unique_ptr<RedisWorker> worker = std::move(workers[i]);
      while (!stop) {
        try {
          if (!worker) worker = std::make_unique<RedisWorker>(options[i], runner);
          worker->serve(stop);
        } catch (const std::exception& e) {
          // Redis restarted or the network dropped: the server re-adds what was lost.
          spdlog::warn("locomod worker {}: {}; reconnecting", options[i].name, e.what());
          if (worker) rollouts += worker->rollouts();
          worker.reset();
          std::this_thread::sleep_for(std::chrono::seconds(1));
        }
      }
      if (worker) rollouts += worker->rollouts();
    });
  signals.wait();
  stop = true;
  for (std::thread& t : threads) t.join();
  spdlog::info("locomod worker {}: stopped after {} rollouts", name, rollouts.load());
}

}  // namespace

void register_worker(CLI::App& app) {
  auto o = std::make_shared<WorkerOptions>();
  CLI::App* cmd = app.add_subcommand("worker", "Run rollouts for a job server started with --redis (any host that "
                                               "reaches the Redis server); see docs/server.md");
  cmd->add_option("--redis", o->redis, "redis://HOST:PORT of the server's Redis")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Rollouts run at once by this process")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--name", o->name, "Consumer name (default: HOST-PID); unique per worker");
  cmd->add_option("--claim-after", o->claim_after,
                  "Seconds a task may stay unacknowledged on another worker before this one takes it over")
      ->check(finite_in(0.1, 86400.0))
      ->capture_default_str();
  cmd->callback([o] { work(*o); });
}

}  // namespace locomod::cli
