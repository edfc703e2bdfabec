// End to end: the `locomod submit|jobs|status|cancel|weights` commands against `locomod serve`.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/weight_set_io.h"
#include "process_support.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;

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
  const std::string id = submitted.substr(0, 16);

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
  const std::string long_id = test::read_text(dir.path() + "/big.log").substr(0, 16);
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
