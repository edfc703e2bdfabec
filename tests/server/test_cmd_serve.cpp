// End to end: `locomod serve` killed with SIGKILL and restarted, against `locomod train`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

#include "core/weight_set_io.h"
#include "evaluation_test_support.h"
#include "process_support.h"
#include "server/jobs/api_client.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

const char* const kJob = R"({"behaviour": "base", "iterations": 80, "rollouts": 4, "rollout_seconds": 1.5, "seed": 11})";

/// The reward_mean column of a `locomod train` log.csv.
std::vector<double> train_log_means(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<double> means;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int c = 0; c < 3; ++c) std::getline(row, cell, ',');
    means.push_back(std::stod(cell));
  }
  return means;
}

std::vector<std::string> serve_args(int port, const std::string& data) {
  return {"serve", "--listen", "127.0.0.1:" + std::to_string(port), "--data", data, "--workers", "2"};
}

}  // namespace

TEST_CASE("serve: SIGKILL at five random moments, each restart resumes - weights bit-identical to train",
          "[cmd_serve][e2e]") {
  test::TempDir dir("serve-kill");
  const std::string job_file = dir.path() + "/job.json";
  std::ofstream(job_file) << kJob;
  REQUIRE(test::run_locomod({"train", job_file, "--out", dir.path() + "/ref", "--quiet"}, dir.path() + "/train.log") == 0);

  const int port = test::free_port();
  const std::string data = dir.path() + "/data", log = dir.path() + "/serve.log";
  auto server = std::make_unique<test::Child>(serve_args(port, data), log);
  REQUIRE(test::wait_for_server(port));
  ApiClient api("http://127.0.0.1:" + std::to_string(port), "");
  const std::string id = api.post("/jobs", kJob)["id"];

  std::mt19937 rng(std::random_device{}());
  // At most 1.5 s in all: less than the job takes even on an idle machine (about 2 s of
  // rollouts), so that every kill hits it while it trains.
  std::uniform_int_distribution<int> delay_ms(30, 300);
  int kills_while_running = 0;
  std::vector<int> killed_at;  // iterations committed when each kill hit
  for (int kill = 0; kill < 5; ++kill) {
    const int d = delay_ms(rng);
    std::this_thread::sleep_for(std::chrono::milliseconds(d));
    const nlohmann::json before = api.get("/jobs/" + id);
    server->kill_now();
    INFO("kill " << kill << " after " << d << " ms at iteration " << before["iteration"]);
    killed_at.push_back(before["iteration"]);
    kills_while_running += before["state"] != "done";
    server = std::make_unique<test::Child>(serve_args(port, data), log);
    REQUIRE(test::wait_for_server(port));
  }
  CHECK(kills_while_running == 5);  // every kill hit the job while it was training
  REQUIRE(test::eventually([&] { return api.get("/jobs/" + id)["state"] == "done"; }, 60s));

  for (const char* kind : {"latest", "best_mean", "best_max"}) {
    INFO(kind);
    const WeightSet ref = read_weight_set(dir.path() + "/ref/" + kind + ".json");
    const WeightSet got = weight_set_from_json(api.get("/jobs/" + id + "/weights/" + kind), kind);
    CHECK(got.weights == ref.weights);  // bit for bit
    CHECK(got.provenance.iteration == ref.provenance.iteration);
    CHECK(got.provenance.reward == ref.provenance.reward);
  }
  // Every iteration exactly once, each with the reward the uninterrupted run saw.
  const nlohmann::json curve = api.get("/jobs/" + id + "/curve")["curve"];
  const std::vector<double> ref_means = train_log_means(dir.path() + "/ref/log.csv");
  REQUIRE(curve.size() == 80);
  REQUIRE(ref_means.size() == 80);
  for (int i = 0; i < 80; ++i) {
    CHECK(curve[i]["iteration"] == i);
    CHECK(curve[i]["mean"].get<double>() == Approx(ref_means[i]).epsilon(1e-8));
  }
  CHECK(server->stop(SIGTERM) == 0);
}

TEST_CASE("serve: an evaluation killed after each of three batches resumes - the report of locomod eval",
          "[cmd_serve][e2e]") {
  test::TempDir dir("serve-kill-eval");
  nlohmann::json plan = test::tree_plan();
  plan["cases"][0]["seeds"] = {{"from", 101}, {"count", 14}};
  for (nlohmann::json& c : plan["cases"]) c["seconds"] = 2;  // 60 rollouts of 2 s: four batches
  const std::string plan_file = test::write_json(dir.path() + "/plan.json", plan);
  REQUIRE(test::run_locomod({"eval", plan_file, "--out", dir.path() + "/ref", "--workers", "2"},
                            dir.path() + "/eval.log") == 0);

  const int port = test::free_port();
  const std::string data = dir.path() + "/data", log = dir.path() + "/serve.log";
  auto server = std::make_unique<test::Child>(serve_args(port, data), log);
  REQUIRE(test::wait_for_server(port));
  ApiClient api("http://127.0.0.1:" + std::to_string(port), "");
  const std::string id = api.post("/evals?path=" + plan_file, plan.dump())["id"];
  std::vector<int> killed_at;  // rollouts committed when each kill hit
  for (int kill = 0; kill < 3; ++kill) {
    // Right after each further batch is committed (16 rollouts), whatever the machine's load:
    // the batch then in flight is lost and must be run again.
    nlohmann::json before;
    REQUIRE(test::eventually([&] { return (before = api.get("/evals/" + id))["done"] >= 16 * (kill + 1); }, 60s));
    server->kill_now();
    killed_at.push_back(before["state"] == "done" ? -1 : before["done"].get<int>());
    server = std::make_unique<test::Child>(serve_args(port, data), log);
    REQUIRE(test::wait_for_server(port));
  }
  INFO("rollouts committed at the kills: " << nlohmann::json(killed_at).dump());
  CHECK(std::count(killed_at.begin(), killed_at.end(), -1) == 0);  // every kill hit it while it ran
  REQUIRE(test::eventually([&] { return api.get("/evals/" + id)["state"] == "done"; }, 60s));
  CHECK(api.get("/evals/" + id)["done"] == 60);
  httplib::Client client("127.0.0.1", port);
  CHECK(client.Get(("/evals/" + id + "/report.json").c_str())->body == test::read_text(dir.path() + "/ref/report.json"));
  CHECK(server->stop(SIGTERM) == 0);
}

TEST_CASE("serve: a non-loopback listen without a token is refused", "[cmd_serve][e2e]") {
  test::TempDir dir("serve-open");
  const std::string log = dir.path() + "/serve.log";
  const std::string listen = "0.0.0.0:" + std::to_string(test::free_port());
  CHECK(test::run_locomod({"serve", "--listen", listen, "--data", dir.path() + "/data"}, log, 20s) == 1);
  CHECK(test::read_text(log).find("without a token") != std::string::npos);
}

TEST_CASE("serve: with --token, requests without it get 401", "[cmd_serve][e2e]") {
  test::TempDir dir("serve-token");
  const int port = test::free_port();
  test::Child server({"serve", "--listen", "0.0.0.0:" + std::to_string(port), "--data", dir.path() + "/data", "--token",
                      "tok-123"},
                     dir.path() + "/serve.log");
  REQUIRE(test::wait_for_server(port));
  const std::string url = "http://127.0.0.1:" + std::to_string(port);
  try {
    ApiClient(url, "").get("/jobs");
    FAIL("answered without a token");
  } catch (const ApiError& e) {
    CHECK(e.status() == 401);
  }
  CHECK(ApiClient(url, "tok-123").get("/jobs")["jobs"].empty());
}

TEST_CASE("serve: an empty or foreign locomod.db is refused at start, naming it - a fresh folder starts",
          "[cmd_serve][e2e]") {
  test::TempDir dir("serve-db");
  const std::string data = dir.path() + "/data", log = dir.path() + "/serve.log";
  std::filesystem::create_directories(data);
  std::ofstream(data + "/locomod.db").close();  // zero bytes
  const std::vector<std::string> serve = {"serve", "--listen", "127.0.0.1:" + std::to_string(test::free_port()),
                                          "--data", data};
  CHECK(test::run_locomod(serve, log, 20s) == 1);
  CHECK_THAT(test::read_text(log), Catch::Contains(data + "/locomod.db: an empty file (0 bytes)"));
  CHECK(std::filesystem::file_size(data + "/locomod.db") == 0);
  std::ofstream(data + "/locomod.db") << std::string(4096, 'x');
  CHECK(test::run_locomod(serve, log, 20s) == 1);
  CHECK_THAT(test::read_text(log), Catch::Contains(data + "/locomod.db: not an intact SQLite database"));
  // A missing file is a fresh database: the server starts.
  std::filesystem::remove(data + "/locomod.db");
  test::Child server(serve, log);
  CHECK(test::wait_for_server(std::stoi(serve[2].substr(serve[2].rfind(':') + 1))));
}
