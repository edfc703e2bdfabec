// Benchmark of GET /jobs over a large store (not a test: its numbers depend on the machine and
// its load; docs/server.md, "Queries"). Fills locomod.db with N finished jobs (three states, four
// behaviours, two robots, every tenth tagged "sweep", one in fifty with notes, the newest with
// a curve of 100 iterations), starts the
// API on it and times one page of 50 for each kind of query from a fresh client, against
// the target of 50 ms; and the whole list for comparison. --data DIR stores the jobs there and
// keeps them (for bench_dashboard.mjs, which times the page on them).
//   bench_job_queries [--jobs 10000] [--repeats 20] [--data DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <httplib.h>
#include <spdlog/spdlog.h>

#include "../server/api_test_support.h"
#include "../server/server_test_support.h"
#include "server/jobs/http_api.h"

using namespace locomod;
using Clock = std::chrono::steady_clock;

namespace {

/// N jobs copied from one submitted through the store, in one transaction: a store of that size
/// in seconds, not the minutes of N commits.
void fill(const std::string& dir, int jobs) {
  const std::string path = dir + "/locomod.db";
  {
    JobStore store(path);
    const std::string text = R"({"behaviour": "base", "rollouts": 8, "iterations": 100})";
    store.create("job-0000000000000000", parse_job(nlohmann::json::parse(text), "bench", *test::plugins(), {}),
                 nlohmann::json::parse(text));
  }
  SqliteDb db(path);
  db.exec("BEGIN");
  db.exec("WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n WHERE i < " + std::to_string(jobs - 1) +
          ") INSERT INTO jobs (id, seq, name, behaviour, status, submitted, job, iterations, iteration, sigma, "
          "mean_reward, best_mean_reward, best_max_reward, created, updated, notes) "
          "SELECT printf('job-%016x', i), i + 1, 'run ' || i, "
          "CASE i % 4 WHEN 0 THEN 'base' WHEN 1 THEN 'obstacle' WHEN 2 THEN 'posture' ELSE 'direction' END, "
          "CASE i % 3 WHEN 0 THEN 'done' WHEN 1 THEN 'failed' ELSE 'cancelled' END, submitted, "
          "CASE i % 2 WHEN 0 THEN job ELSE json_set(job, '$.robot', 'quad') END, "
          "100, 100, 0.01, (i % 97) * 1.0, (i % 89) * 1.0, (i % 83) * 1.0, created + i, updated + i, "
          "CASE WHEN i % 50 = 0 THEN 'notes of run ' || i ELSE '' END "
          "FROM n, jobs WHERE jobs.id = 'job-0000000000000000'");
  db.exec("UPDATE jobs SET status = 'done' WHERE id = 'job-0000000000000000'");
  db.exec("INSERT INTO job_tags (job, tag) SELECT id, 'sweep' FROM jobs WHERE seq % 10 = 0");
  // The newest job's 100 iterations: the curve the page plots first.
  db.exec("WITH RECURSIVE n(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM n WHERE i < 99) "
          "INSERT INTO iterations (job, iteration, sigma, mean, max, min, failures, terms, theta, seconds) "
          "SELECT (SELECT id FROM jobs ORDER BY created DESC LIMIT 1), i, 0.01, i * 0.01, i * 0.02, 0, 0, "
          "'{\"distance\": {\"mean\": 1, \"max\": 2, \"min\": 0}}', '[]', 0.5 FROM n");
  db.exec("COMMIT");
}

struct Timing {
  double median, worst;
  size_t bytes;
  int64_t total;
};

Timing time_get(int port, const std::string& path, int repeats) {
  std::vector<double> ms;
  size_t bytes = 0;
  int64_t total = 0;
  for (int i = 0; i < repeats; ++i) {
    httplib::Client client("127.0.0.1", port);  // fresh, as a page's first request is
    const Clock::time_point start = Clock::now();
    const auto r = client.Get(path);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    if (!r || r->status != 200) throw std::runtime_error("GET " + path + " failed");
    bytes = r->body.size();
    total = nlohmann::json::parse(r->body)["total"];
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.back(), bytes, total};
}

}  // namespace

int main(int argc, char** argv) {
  int jobs = 10000, repeats = 20;
  std::string kept;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--jobs")) jobs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--data")) kept = argv[i + 1];
  }
  spdlog::set_level(spdlog::level::warn);
  test::TempDir dir("bench-job-queries");
  const std::string data = kept.empty() ? dir.path() : kept;
  std::filesystem::create_directories(data);
  const Clock::time_point filling = Clock::now();
  fill(data, jobs);
  std::printf("%d jobs stored in %.1f s\n", jobs, std::chrono::duration<double>(Clock::now() - filling).count());
  JobService service(test::job_options(data), test::plugins(), std::make_shared<test::FakeExecutor>());
  HttpApi api(service, "");
  test::Serving serving(api);
  const std::vector<std::string> queries = {
      "/jobs?limit=50&sort=-created",
      "/jobs?limit=50&state=done&sort=-created",
      "/jobs?limit=50&behaviour=obstacle&robot=quad",
      "/jobs?limit=50&tag=sweep&sort=-best_mean_reward",
      "/jobs?limit=50&q=notes%20of&sort=name",
      "/jobs?limit=50&state=failed&offset=3000",
      "/jobs",
  };
  std::printf("%-50s %10s %10s %8s %10s %s\n", "query", "median ms", "worst ms", "total", "bytes", "(target < 50 ms a page)");
  bool met = true;
  for (const std::string& q : queries) {
    const Timing t = time_get(serving.port(), q, q == "/jobs" ? std::max(1, repeats / 5) : repeats);
    const bool page = q != "/jobs";
    if (page) met = met && t.median < 50;
    std::printf("%-50s %10.1f %10.1f %8lld %10zu %s\n", q.c_str(), t.median, t.worst, static_cast<long long>(t.total),
                t.bytes, page ? (t.median < 50 ? "ok" : "SLOW") : "(the whole list)");
  }
  return met ? 0 : 1;
}
