// `locomod serve`: the job server (HTTP API, SQLite job store, local pool or Redis workers).
#include <malloc.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <memory>
#include <thread>

#include <spdlog/spdlog.h>

#include "server/cli/commands.h"
#include "server/cli/eval_limit_options.h"
#include "server/cli/stop_signals.h"
#include "server/cluster/redis_executor.h"
#include "server/execution/local_pool.h"
#include "server/jobs/campaign_service.h"
#include "server/jobs/eval_service.h"
#include "server/jobs/campaign_watch.h"
#include "server/jobs/event_hub.h"
#include "server/jobs/http_api.h"
#include "server/jobs/http_routes.h"

namespace locomod::cli {

namespace {

struct ServeOptions {
  std::string listen = "127.0.0.1:8080";
  std::string data = "locomod-data";
  int workers = 0;
  int max_running = 4;
  std::string redis;
  std::string token;
  bool durable = false;
  HttpOptions http;
  int header_timeout_s = 10, keep_alive_timeout_s = 5;
  EvalLimits eval_limits;
};

void split_listen(const std::string& listen, std::string& host, int& port) {
  const size_t colon = listen.rfind(':');
  if (colon == std::string::npos) throw std::invalid_argument("--listen '" + listen + "': expected HOST:PORT");
  host = listen.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  try {
    size_t used = 0;
    port = std::stoi(listen.substr(colon + 1), &used);
    if (used != listen.size() - colon - 1 || port < 0 || port > 65535) throw std::out_of_range("port");
  } catch (const std::exception&) {
    throw std::invalid_argument("--listen '" + listen + "': bad port");
  }
}

/// Where the rollouts run, and what GET /workers tells of the workers (Redis only).
struct Workers {
  std::shared_ptr<Executor> executor;
  std::function<nlohmann::json()> heartbeats;
};

Workers make_workers(const ServeOptions& o, const std::shared_ptr<const PluginRegistry>& plugins) {
  if (o.redis.empty()) return {std::make_shared<LocalPool>(plugins, o.workers), {}};
  auto redis = std::make_shared<RedisExecutor>(o.redis);
  return {redis, [redis] {
            nlohmann::json out = nlohmann::json::array();
            for (const WorkerHeartbeat& w : redis->heartbeats())
              out.push_back({{"name", w.name}, {"last_seen", w.last_seen}, {"alive", w.alive}});
            return out;
          }};
}

/// Serves until a stop signal, which ends the event streams at once and then the API.
void serve_until_stopped(HttpApi& api, EventHub& events, const StopSignals& signals) {
  std::thread waiter([&] {
    const int sig = signals.wait();
    spdlog::info("locomod serve: signal {}, stopping (unfinished jobs resume on the next start)", sig);
    events.close();
    api.stop();
  });
  api.serve();
  // serve() also returns when listening fails; make the waiter return in every case.
  kill(getpid(), SIGTERM);
  waiter.join();
}

void serve(ServeOptions o) {
  if (o.token.empty()) {
    if (const char* env = std::getenv("LOCOMOD_TOKEN")) o.token = env;
  }
  std::string host;
  int port = 0;
  split_listen(o.listen, host, port);

  const StopSignals signals;
  // One malloc arena per core, not glibc's eight per core: each of the 256 request threads would
  // otherwise keep the peak of the largest body it parsed (+217 MB after 160 refused 1 MB
  // requests, +31 MB with this; bench_refusals, docs/server.md).
  mallopt(M_ARENA_MAX, static_cast<int>(std::max(2u, std::thread::hardware_concurrency())));

  auto plugins = std::make_shared<const PluginRegistry>(PluginRegistry::load_default());
  const Workers workers = make_workers(o, plugins);
  const std::shared_ptr<Executor>& executor = workers.executor;
  JobServiceOptions so;
  so.data_dir = o.data;
  so.max_running = o.max_running;
  so.durable = o.durable;
  // Before the service: its runners publish from the moment it resumes a job.
  EventHub events;
  JobService service(so, plugins, executor, job_events_for(events));
  EvalServiceOptions eo;
  eo.data_dir = o.data;
  eo.durable = o.durable;
  eo.limits = o.eval_limits;  // evaluation steps of campaigns too
  eo.on_change = [&events](const nlohmann::json& e) { events.publish("eval", e); };
  EvalService evals(eo, service);  // after the job service, whose executor it uses: stops first
  CampaignService campaigns(service, o.data, &evals);
  CampaignWatch campaign_events(campaigns, events);
  ApiServices services{service};
  services.evals = &evals;
  services.campaigns = &campaigns;
  services.events = &events;
  services.worker_heartbeats = workers.heartbeats;
  o.http.connections.header_timeout = std::chrono::seconds(o.header_timeout_s);
  o.http.connections.keep_alive_timeout = std::chrono::seconds(o.keep_alive_timeout_s);
  HttpApi api(services, o.token, o.http);
  port = api.bind(host, port);
  spdlog::info("locomod serve: listening on http://{}:{} (data {}, {}{})", host, port, o.data,
               o.redis.empty() ? "local pool of " + std::to_string(executor->workers()) + " workers" : "redis " + o.redis,
               o.token.empty() ? ", no token: loopback only" : ", bearer token required");
  serve_until_stopped(api, events, signals);
}

}  // namespace

void register_serve(CLI::App& app) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* cmd = app.add_subcommand("serve", "Run the job server: HTTP/JSON API, SQLite job store, training on a "
                                              "local worker pool or on Redis workers; see docs/server.md");
  cmd->add_option("--listen", o->listen, "HOST:PORT to listen on (non-loopback needs a token)")->capture_default_str();
  cmd->add_option("--data", o->data, "Data folder: locomod.db and weights/")->capture_default_str();
  cmd->add_option("--workers", o->workers, "Local worker threads (default: one per core); ignored with --redis")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--max-running", o->max_running, "Jobs trained at the same time; they share the workers")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--redis", o->redis, "redis://HOST:PORT: run rollouts on `locomod worker` processes");
  cmd->add_option("--token", o->token, "Bearer token every request must carry (default: $LOCOMOD_TOKEN)");
  // Connections and who may connect (docs/server.md, "Connections" and "Host and Origin").
  ConnectionLimits& c = o->http.connections;
  cmd->add_option("--allowed-host", o->http.allowed_hosts,
                  "Host name (or address) clients may reach the server by, besides loopback; repeatable");
  cmd->add_option("--header-timeout", o->header_timeout_s, "Seconds a request's line and headers may take to arrive")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  cmd->add_option("--keep-alive-timeout", o->keep_alive_timeout_s, "Seconds an idle connection is kept between requests")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  cmd->add_option("--max-connections", c.max_connections, "Open connections in all (at most the open-file limit)")
      ->check(CLI::Range(16, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--max-connections-per-client", c.max_connections_per_client, "Open connections from one address")
      ->check(CLI::Range(4, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--max-event-streams", c.max_event_streams, "GET /events streams open at once (one thread each)")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  cmd->add_flag("--durable", o->durable, "Sync every iteration's commit to disk (survives power loss; slower)");
  add_eval_limit_options(cmd, o->eval_limits);
  cmd->callback([o] { serve(*o); });
}

}  // namespace locomod::cli
