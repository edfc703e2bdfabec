// Benchmark of the HTTP API against stalled clients (not a test: its numbers depend on the
// machine and its load). Opens connections that send a request line and one header and then
// nothing, and times GET /health, each on a fresh connection, while they hang.
//   bench_http [--connections 64] [--requests 20]
#include <algorithm>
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
#include "server/jobs/http_api.h"

using namespace locomod;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// Milliseconds of `n` GET /health, each on a new connection; a failed request counts as -1.
std::vector<double> time_health(int port, int n) {
  std::vector<double> ms;
  for (int i = 0; i < n; ++i) {
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(std::chrono::seconds(300));
    const Clock::time_point start = Clock::now();
    const auto r = client.Get("/health");
    ms.push_back(r && r->status == 200 ? ms_since(start) : -1);
  }
  return ms;
}

void report(const char* what, std::vector<double> ms) {
  const double first = ms.front();
  std::sort(ms.begin(), ms.end());
  std::printf("GET /health, %s: first %.1f ms, median %.1f ms, max %.1f ms (%zu requests, %s)\n", what, first,
              ms[ms.size() / 2], ms.back(), ms.size(),
              ms.front() < 0 ? "SOME FAILED" : "all answered 200");
}

}  // namespace

int main(int argc, char** argv) {
  int connections = 64, requests = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--connections")) connections = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--requests")) requests = std::atoi(argv[i + 1]);
  }
  spdlog::set_level(spdlog::level::warn);
  test::TempDir dir("bench-http");
  JobServiceOptions o;
  o.data_dir = dir.path();
  JobService service(o, test::plugins(), std::make_shared<test::FakeExecutor>());
  HttpApi api(service, "");
  const int port = api.bind("127.0.0.1", 0);
  std::thread server([&] { api.serve(); });
  if (!test::eventually([&] { return bool(httplib::Client("127.0.0.1", port).Get("/health")); }))
    throw std::runtime_error("the server did not come up");

  report("no other connection", time_health(port, requests));
  {
    std::vector<std::unique_ptr<test::RawConnection>> stalled;
    for (int i = 0; i < connections; ++i) {
      stalled.push_back(std::make_unique<test::RawConnection>(port));
      stalled.back()->send(test::kHalfOpenRequest);
    }
    const std::string what = std::to_string(connections) + " half-open connections";
    report(what.c_str(), time_health(port, requests));
  }
  api.stop();
  server.join();
  return 0;
}
