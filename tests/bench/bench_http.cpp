// Benchmark of the HTTP API against clients that wait (not a test: its numbers depend on the
// machine and its load; docs/server.md, "Connections"). Against a server with a token it opens,
// all at once, idle keep-alive connections, event streams and clients that send their request
// head one byte a second, first without the token and then with it, and from many loopback
// addresses or from one; meanwhile it times GET /health and GET / from a fresh client, and
// after closing them, how long until the server is back to normal.
//   bench_http [--idle 1000] [--streams 500] [--slow 300] [--probes 40]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include <httplib.h>
#include <spdlog/spdlog.h>

#include "../server/raw_http_support.h"
#include "../server/server_test_support.h"
#include "server/jobs/event_hub.h"
#include "server/jobs/http_api.h"
#include "server/jobs/http_routes.h"

using namespace locomod;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kToken = "bench-token";

struct Counts {
  int idle = 1000, streams = 500, slow = 300, probes = 40;
};

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// One GET from a fresh client with the token: milliseconds, or -1 when it failed.
double timed_get(int port, const char* path) {
  httplib::Client client("127.0.0.1", port);
  client.set_connection_timeout(10s);
  client.set_read_timeout(10s);
  client.set_bearer_token_auth(kToken.c_str());
  const Clock::time_point start = Clock::now();
  const auto r = client.Get(path);
  return r && r->status == 200 ? ms_since(start) : -1;
}

/// A server with a token and an event hub, on a free loopback port, with the default limits.
struct Server {
  Server() : dir("bench-http"), service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>()),
             api(services(), kToken) {
    port = api.bind("127.0.0.1", 0);
    thread = std::thread([this] { api.serve(); });
    if (!test::eventually([&] { return timed_get(port, "/health") >= 0; })) throw std::runtime_error("no server");
  }
  ~Server() {
    api.stop();
    thread.join();
  }
  static JobServiceOptions options(const std::string& dir) {
    JobServiceOptions o;
    o.data_dir = dir;
    return o;
  }
  ApiServices services() {
    ApiServices s{service};
    s.events = &hub;
    return s;
  }
  test::TempDir dir;
  JobService service;
  EventHub hub;
  HttpApi api;
  int port = 0;
  std::thread thread;
};

using Connections = std::vector<std::unique_ptr<test::RawConnection>>;

/// Runs one scenario and prints its line; false when an acceptance limit was missed.
bool scenario(const Counts& n, bool with_token, int sources) {
  Server s;
  const std::string auth = with_token ? "Authorization: Bearer " + kToken + "\r\n" : "";
  int next = 0;
  // Each group's connections go round `sources` loopback addresses (127.0.0.1 is the prober's own).
  const auto source = [&] { return sources == 1 ? std::string("127.0.0.1") : "127.0.1." + std::to_string(1 + next++ % sources); };
  Connections idle, streams, slow;
  for (int i = 0; i < n.idle; ++i) {
    idle.push_back(std::make_unique<test::RawConnection>(s.port, 10s, source()));
    // With the token a request makes it a kept-alive connection; without, a refusal would close
    // it, so it sends nothing.
    if (with_token) idle.back()->send("GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n" + auth + "\r\n");
  }
  for (int i = 0; i < n.streams; ++i) {
    streams.push_back(std::make_unique<test::RawConnection>(s.port, 10s, source()));
    streams.back()->send("GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n" + auth + "\r\n");
  }
  const std::string head = "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n" + auth + "X-Slow: " + std::string(4096, 'a');
  for (int i = 0; i < n.slow; ++i) slow.push_back(std::make_unique<test::RawConnection>(s.port, 10s, source()));
  std::atomic<bool> dripping{true};
  std::thread drip([&] {
    for (size_t at = 0; dripping && at < head.size(); ++at) {
      for (auto& c : slow) c->send(head.substr(at, 1));
      for (int i = 0; i < 10 && dripping; ++i) std::this_thread::sleep_for(100ms);  // one byte a second
    }
  });
  const Clock::time_point opened = Clock::now();
  std::vector<double> health;
  int page_ok = 0;
  for (int i = 0; i < n.probes; ++i) {
    health.push_back(timed_get(s.port, "/health"));
    page_ok += timed_get(s.port, "/") >= 0;
    std::this_thread::sleep_for(50ms);
  }
  const double probing_s = ms_since(opened) / 1000;
  int streams_open = int(s.hub.subscribers()), refused = 0;
  for (auto& c : streams) refused += c->read_answer(20ms).status == 503;
  dripping = false;
  drip.join();
  idle.clear();
  streams.clear();
  slow.clear();
  // Back to normal: /health within 200 ms and a new event stream opened.
  const Clock::time_point closed = Clock::now();
  double normal_ms = -1;
  while (ms_since(closed) < 10000 && normal_ms < 0) {
    const double h = timed_get(s.port, "/health");
    test::RawConnection c(s.port);
    c.send("GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer " + kToken + "\r\n\r\n");
    const bool stream = c.read_answer(200ms).status == 200 || test::eventually([&] { return s.hub.subscribers() > 0; }, 200ms);
    if (h >= 0 && h < 200 && stream) normal_ms = ms_since(closed);
  }
  const int failed = int(std::count(health.begin(), health.end(), -1.0));
  std::sort(health.begin(), health.end());
  const double median = health[health.size() / 2], worst = health.back();
  std::printf("%-13s %-16s | /health median %6.1f ms, worst %7.1f ms, %d failed | GET / %d/%d | streams %d open, "
              "%d got 503 | %.1f s under load | normal again after %.0f ms\n",
              with_token ? "with token" : "without token",
              sources == 1 ? "from 127.0.0.1" : ("from " + std::to_string(sources) + " addresses").c_str(), median,
              worst, failed, page_ok, n.probes, streams_open, refused, probing_s, normal_ms);
  return failed == 0 && median < 200 && worst < 1000 && page_ok == n.probes && normal_ms >= 0 && normal_ms < 2000;
}

}  // namespace

int main(int argc, char** argv) {
  Counts n;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--idle")) n.idle = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--streams")) n.streams = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--slow")) n.slow = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--probes")) n.probes = std::max(1, std::atoi(argv[i + 1]));
  }
  spdlog::set_level(spdlog::level::warn);
  std::printf("%d idle keep-alive connections, %d event streams, %d heads at one byte a second, against a server "
              "with a token (default limits)\n",
              n.idle, n.streams, n.slow);
  bool met = true;
  for (const bool token : {false, true})
    for (const int sources : {20, 1}) met = scenario(n, token, sources) && met;
  std::printf("%s\n", met ? "acceptance met: median < 200 ms, worst < 1 s, page loads, normal within 2 s"
                          : "ACCEPTANCE MISSED");
  return met ? 0 : 1;
}
