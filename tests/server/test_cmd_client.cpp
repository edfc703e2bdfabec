// End to end: the `locomod submit|jobs|status|cancel|weights` commands against `locomod serve`.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/weight_set_io.h"
#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

/// What `submit` prints first: the id.
std::string first_word(const std::string& text) { return text.substr(0, text.find_first_of(" \n")); }

}  // namespace

TEST_CASE("client commands: submit --wait, jobs, status, weights, cancel, over a token", "[cmd_client][e2e]") {
  test::TempDir dir("client");
  const int port = test::free_port();
  test::Child server({"serve", "--listen", "127.0.0.1:" + std::to_string(port), "--data", dir.path() + "/data",
                      "--token", "abc"},
                     dir.path() + "/serve.log");
  REQUIRE(test::wait_for_server(port));
  const std::vector<std::string> remote = {"--server", "http://127.0.0.1:" + std::to_string(port), "--token", "abc"};
  auto cmd = [&](std::vector<std::string> a, const std::string& log) {
    a.insert(a.end(), remote.begin(), remote.end());
    return test::run_locomod(a, dir.path() + "/" + log);
  };
  const std::string small = dir.path() + "/small.json", big = dir.path() + "/big.json", bad = dir.path() + "/bad.json";
  std::ofstream(small) << R"({"behaviour": "base", "iterations": 3, "rollouts": 2, "rollout_seconds": 0.5})";
  std::ofstream(big) << R"({"behaviour": "base", "iterations": 10000, "rollouts": 2, "rollout_seconds": 2})";
  std::ofstream(bad) << R"({"behaviour": "base", "iterations": "lots"})";

  REQUIRE(cmd({"submit", small, "--wait"}, "submit.log") == 0);
  const std::string submitted = test::read_text(dir.path() + "/submit.log");
  CHECK(submitted.find("done") != std::string::npos);
  CHECK(submitted.find("base iteration   3/3  reward mean") != std::string::npos);  // progress, as train prints it
  const std::string id = first_word(submitted);

  REQUIRE(cmd({"jobs"}, "jobs.log") == 0);
  const std::string listed = test::read_text(dir.path() + "/jobs.log");
  CHECK(listed.rfind("ID ", 0) == 0);  // a header line first
  CHECK(listed.find("UPDATED") != std::string::npos);
  CHECK(listed.find(id) != std::string::npos);
  CHECK(listed.find(" 0 s ") != std::string::npos);  // a finished job has no time left, in words
  CHECK(listed.find("e+09") == std::string::npos);    // no raw epoch numbers
  REQUIRE(cmd({"status", id, "--json"}, "status.log") == 0);
  CHECK(test::read_text(dir.path() + "/status.log").find("\"iteration\": 3") != std::string::npos);
  REQUIRE(cmd({"weights", id, "--kind", "latest", "--out", dir.path() + "/w.json"}, "weights.log") == 0);
  CHECK(read_weight_set(dir.path() + "/w.json").provenance.iteration == 3);
  // As the README writes it: the kind after the id.
  REQUIRE(cmd({"weights", id, "best_mean", "--out", dir.path() + "/b.json"}, "weights.log") == 0);
  CHECK(read_weight_set(dir.path() + "/b.json").behaviour == "base");

  CHECK(cmd({"submit", bad}, "bad.log") == 1);
  CHECK(test::read_text(dir.path() + "/bad.log").find("iterations") != std::string::npos);

  REQUIRE(cmd({"submit", big}, "big.log") == 0);
  const std::string long_id = first_word(test::read_text(dir.path() + "/big.log"));
  REQUIRE(cmd({"cancel", long_id}, "cancel.log") == 0);
  CHECK(test::read_text(dir.path() + "/cancel.log").find("cancelled") != std::string::npos);

  REQUIRE(cmd({"delete", id}, "delete.log") == 0);
  CHECK(test::read_text(dir.path() + "/delete.log").find("deleted " + id) != std::string::npos);
  CHECK(cmd({"status", id}, "gone.log") == 1);
  CHECK(test::read_text(dir.path() + "/gone.log").find("404") != std::string::npos);

  // Without the token the server refuses, and the client says so.
  CHECK(test::run_locomod({"jobs", "--server", remote[1]}, dir.path() + "/anon.log") == 1);
  CHECK(test::read_text(dir.path() + "/anon.log").find("401") != std::string::npos);
}

TEST_CASE("submit PLAN.json --wait: the server's report.json is the one locomod eval PLAN.json writes",
          "[cmd_client][e2e]") {
  test::TempDir dir("client-eval");
  const int port = test::free_port();
  test::Child server({"serve", "--listen", "127.0.0.1:" + std::to_string(port), "--data", dir.path() + "/data",
                      "--workers", "2"},
                     dir.path() + "/serve.log");
  REQUIRE(test::wait_for_server(port));
  const std::string url = "http://127.0.0.1:" + std::to_string(port);
  const std::string plan = test::write_json(dir.path() + "/plan.json", test::tree_plan());
  REQUIRE(test::run_locomod({"eval", plan, "--out", dir.path() + "/local", "--workers", "2"}, dir.path() + "/eval.log") == 0);

  REQUIRE(test::run_locomod({"submit", plan, "--wait", "--server", url}, dir.path() + "/submit.log") == 0);
  const std::string printed = test::read_text(dir.path() + "/submit.log");
  const std::string id = first_word(printed);
  CHECK_THAT(printed, Catch::Contains("tree rollouts 12/12") && Catch::Contains("ROLLOUTS"));
  CHECK_THAT(printed, Catch::Contains("report.json: " + url + "/evals/" + id + "/report.json"));
  httplib::Client client("127.0.0.1", port);
  const auto report = client.Get(("/evals/" + id + "/report.json").c_str());
  REQUIRE(report->status == 200);
  CHECK(report->body == test::read_text(dir.path() + "/local/report.json"));  // byte for byte, plan.path included
  CHECK(client.Get(("/evals/" + id + "/report.csv").c_str())->body == test::read_text(dir.path() + "/local/report.csv"));

  REQUIRE(test::run_locomod({"status", id, "--server", url}, dir.path() + "/status.log") == 0);
  CHECK_THAT(test::read_text(dir.path() + "/status.log"), Catch::Contains("done") && Catch::Contains("12/12"));
  REQUIRE(test::run_locomod({"evals", "--server", url}, dir.path() + "/evals.log") == 0);
  CHECK_THAT(test::read_text(dir.path() + "/evals.log"), Catch::Contains(id) && Catch::Contains("report.html"));
  REQUIRE(test::run_locomod({"delete", id, "--server", url}, dir.path() + "/delete.log") == 0);
  CHECK_THAT(test::read_text(dir.path() + "/delete.log"), Catch::Contains("deleted " + id));

  nlohmann::json bad = test::tree_plan();
  bad["cases"][0]["scene"] = "/etc/passwd";
  const std::string bad_plan = test::write_json(dir.path() + "/bad.json", bad);
  CHECK(test::run_locomod({"submit", bad_plan, "--server", url}, dir.path() + "/bad.log") == 1);
  CHECK_THAT(test::read_text(dir.path() + "/bad.log"), Catch::Contains("cases[0].scene"));
}
