// Benchmark of the job server's refusals (not a test: its numbers depend on the machine and its
// load): the largest evaluation plans and campaigns that fit under the body limit, sent to a
// `locomod serve` child, each refused by its cost before anything is built. Reports the time to
// the answer (median and worst of --repeats) and the server's peak memory growth (VmHWM).
//   bench_refusals [--repeats 20]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../server/process_support.h"
#include "server/jobs/http_support.h"

using namespace locomod;
using Clock = std::chrono::steady_clock;

namespace {

/// A field of /proc/<pid>/status in kB ("VmRSS", "VmHWM").
long proc_kb(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

nlohmann::json plan_of(nlohmann::json cases) {
  return {{"format", "locomod.eval"}, {"version", 1}, {"controller", "weights/morf/base.json"},
          {"baseline", "weights/morf/base.json"}, {"cases", std::move(cases)}};
}

/// One case swept over `params` parameters of `values` values each.
nlohmann::json swept_case(size_t params, size_t values) {
  nlohmann::json set = nlohmann::json::object();
  for (size_t p = 0; p < params; ++p)
    for (size_t v = 0; v < values; ++v) set["plate_height" + std::to_string(p)].push_back(v);
  return {{"scene", "obstacle"}, {"seeds", {1}}, {"set", set}};
}

/// make(n) with the largest n (to 1 %) whose JSON has at most `bytes` bytes.
template <typename Make>
nlohmann::json largest(size_t bytes, Make make) {
  size_t hi = 2;  // doubled up to the first too big: a guess from above could need gigabytes
  while (make(hi).dump().size() <= bytes) hi *= 2;
  size_t lo = hi / 2;
  while (hi - lo > lo / 100 + 1) {
    const size_t mid = (lo + hi) / 2;
    (make(mid).dump().size() <= bytes ? lo : hi) = mid;
  }
  return make(lo);
}

nlohmann::json campaign_of(const std::vector<nlohmann::json>& plans) {
  nlohmann::json steps = {{{"id", "base"}, {"job", {{"behaviour", "base"}, {"iterations", 1}, {"rollouts", 2}}}}};
  for (size_t i = 0; i < plans.size(); ++i) {
    nlohmann::json p = plans[i];
    p["controller"] = "@base";
    steps.push_back({{"id", "eval" + std::to_string(i)}, {"eval", p}});
  }
  return {{"format", "locomod.campaign"}, {"version", 1}, {"steps", steps}};
}

struct Load {
  std::string name, route, body;
};

std::vector<Load> loads() {
  const size_t room = http::kMaxBody - 4096;
  std::vector<Load> out;
  // The audit's 3 kB plan: 4 x 56 sweep values, 9.8 M points.
  out.push_back({"plan, 4 x 56 sweep values", "/evals", plan_of({swept_case(4, 56)}).dump()});
  out.push_back({"plan, 4 sweeps filling 1 MB", "/evals",
                 largest(room, [](size_t n) { return plan_of({swept_case(4, n)}); }).dump()});
  nlohmann::json seeds = nlohmann::json::array();
  for (int i = 0; i < 100; ++i)
    seeds.push_back({{"name", std::to_string(i)}, {"scene", "base"}, {"seeds", {{"from", 0}, {"count", 100000}}}});
  out.push_back({"plan, 100 cases x 100,000 seeds", "/evals", plan_of(seeds).dump()});
  nlohmann::json over = plan_of({{{"scene", "base"}, {"seeds", {{"from", 0}, {"count", 50001}}}}});
  out.push_back({"plan, 100,002 rollouts (just over)", "/evals", over.dump()});
  out.push_back({"plan, recorded seeds filling 1 MB", "/evals", largest(room, [](size_t n) {
                   nlohmann::json seeds = nlohmann::json::array();
                   for (size_t i = 0; i < n; ++i) seeds.push_back(i);
                   return plan_of({{{"scene", "base"}, {"seconds", 3600}, {"seeds", seeds}, {"record", seeds}}});
                 }).dump()});
  // Campaigns: one evaluation step of the largest plan, and 255 steps sharing the body.
  out.push_back({"campaign, 1 step of 4 sweeps filling 1 MB", "/campaigns",
                 largest(room, [](size_t n) { return campaign_of({plan_of({swept_case(4, n)})}); }).dump()});
  out.push_back({"campaign, 255 steps of 4 sweeps", "/campaigns", largest(room, [](size_t n) {
                   return campaign_of(std::vector<nlohmann::json>(255, plan_of({swept_case(4, n)})));
                 }).dump()});
  out.push_back({"campaign, 100 cases x 100,000 seeds", "/campaigns", campaign_of({plan_of(seeds)}).dump()});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 20;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::max(1, std::atoi(argv[++i]));
  const std::string dir = std::string(LOCOMOD_TEST_BINARY_DIR) + "/tmp-bench-refusals";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const int port = test::free_port();
  test::Child server({"serve", "--listen", "127.0.0.1:" + std::to_string(port), "--data", dir + "/data"},
                     dir + "/serve.log");
  if (!test::wait_for_server(port)) {
    std::fprintf(stderr, "bench_refusals: the server did not start (see %s/serve.log)\n", dir.c_str());
    return 1;
  }
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(60, 0);
  client.Get("/health");
  const long rss0 = proc_kb(server.pid(), "VmRSS"), hwm0 = proc_kb(server.pid(), "VmHWM");
  std::printf("server before: VmRSS %.1f MB, VmHWM %.1f MB; body limit %zu bytes; %d repeats\n", rss0 / 1024.0,
              hwm0 / 1024.0, http::kMaxBody, repeats);
  std::printf("%-42s %9s %6s %11s %11s %9s\n", "request", "bytes", "status", "median ms", "worst ms", "peak +MB");
  bool all_fast = true;
  for (const Load& l : loads()) {
    std::vector<double> ms;
    int status = 0;
    for (int r = 0; r < repeats; ++r) {
      const Clock::time_point start = Clock::now();
      const auto res = client.Post(l.route.c_str(), l.body, "application/json");
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      status = res ? res->status : 0;
    }
    std::sort(ms.begin(), ms.end());
    const double growth = (proc_kb(server.pid(), "VmHWM") - hwm0) / 1024.0;
    all_fast = all_fast && ms.back() < 50 && status >= 400 && status < 500;
    std::printf("%-42s %9zu %6d %11.1f %11.1f %9.1f\n", l.name.c_str(), l.body.size(), status, ms[ms.size() / 2],
                ms.back(), growth);
  }
  const long rss1 = proc_kb(server.pid(), "VmRSS"), hwm1 = proc_kb(server.pid(), "VmHWM");
  std::printf("server after: VmRSS %.1f MB (+%.1f), VmHWM %.1f MB (+%.1f); GET /health %d\n", rss1 / 1024.0,
              (rss1 - rss0) / 1024.0, hwm1 / 1024.0, (hwm1 - hwm0) / 1024.0,
              client.Get("/health") ? 200 : 0);
  std::printf("%s\n", all_fast ? "every refusal within 50 ms" : "SOME REFUSAL TOOK 50 ms OR MORE, OR WAS NOT A 4xx");
  return 0;
}
