#include <catch2/catch.hpp>

#include <filesystem>

#include <httplib.h>

#include "server/http_api.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

/// A service on a fake executor behind an API on a free loopback port, served by a thread.
struct Fixture {
  explicit Fixture(const std::string& token = "")
      : dir("http"), service(opts(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>()), api(service, token) {
    port = api.bind("127.0.0.1", 0);
    thread = std::thread([this] { api.serve(); });
    client = std::make_unique<httplib::Client>("127.0.0.1", port);
    REQUIRE(test::eventually([&] { return bool(client->Get("/health")); }));
  }
  ~Fixture() {
    api.stop();
    thread.join();
  }
  static JobServiceOptions opts(const std::string& d) {
    JobServiceOptions o;
    o.data_dir = d;
    return o;
  }
  nlohmann::json body(const httplib::Result& r) { return nlohmann::json::parse(r->body); }

  test::TempDir dir;
  JobService service;
  HttpApi api;
  int port = 0;
  std::thread thread;
  std::unique_ptr<httplib::Client> client;
};

const std::string kJob = R"({"behaviour": "base", "iterations": 5, "rollouts": 3, "seed": 4})";

}  // namespace

TEST_CASE("http api: submit, follow, fetch weights, cancel and delete a job", "[http_api]") {
  Fixture f;
  auto r = f.client->Post("/jobs", kJob, "application/json");
  REQUIRE(r);
  REQUIRE(r->status == 201);
  const std::string id = f.body(r)["id"];
  REQUIRE(test::eventually([&] { return f.body(f.client->Get(("/jobs/" + id).c_str()))["state"] == "done"; }));

  const nlohmann::json job = f.body(f.client->Get(("/jobs/" + id).c_str()));
  CHECK(job["iteration"] == 5);
  CHECK(job["time_left_s"] == 0.0);
  CHECK(job["best_mean_reward"].is_number());
  CHECK(job["sigma"].is_number());
  CHECK(f.body(f.client->Get("/jobs"))["jobs"].size() == 1);
  CHECK(f.body(f.client->Get(("/jobs/" + id + "/curve").c_str()))["curve"].size() == 5);
  for (const char* kind : {"latest", "best_mean", "best_max"}) {
    auto w = f.client->Get(("/jobs/" + id + "/weights/" + kind).c_str());
    REQUIRE(w->status == 200);
    CHECK(f.body(w)["weights"].size() == 60);
  }
  CHECK(f.client->Get(("/jobs/" + id + "/weights/other").c_str())->status == 404);
  CHECK(f.client->Get("/jobs/0000000000000000")->status == 404);
  CHECK(f.client->Post(("/jobs/" + id + "/cancel").c_str(), "", "application/json")->status == 200);
  CHECK(f.body(f.client->Get(("/jobs/" + id).c_str()))["state"] == "done");  // too late to cancel
  CHECK(f.client->Delete(("/jobs/" + id).c_str())->status == 200);
  CHECK(f.client->Get(("/jobs/" + id).c_str())->status == 404);
  CHECK(f.client->Delete(("/jobs/" + id).c_str())->status == 404);
}

TEST_CASE("http api: plugins, health and unknown routes", "[http_api]") {
  Fixture f;
  const nlohmann::json plugins = f.body(f.client->Get("/plugins"));
  CHECK(plugins["plugins"].size() >= 1);
  CHECK(f.body(f.client->Get("/health"))["status"] == "ok");
  auto r = f.client->Get("/no/such/thing");
  CHECK(r->status == 404);
  CHECK(f.body(r).contains("error"));
}

TEST_CASE("http api: 100 malformed submissions get 4xx with a message, nothing is stored", "[http_api]") {
  Fixture f;
  std::vector<std::string> bad = {"", "{", "}", "[1,2", "{\"behaviour\": }", "nul", "\"base\"", "42", "[]", "null",
                                  "{\"behaviour\": \"base\",}", "{'behaviour': 'base'}", std::string("{\"a\":\"\xff\"}")};
  const std::vector<std::pair<std::string, std::vector<std::string>>> fields = {
      {"behaviour", {"\"nope\"", "3", "null", "[]", "\"\"", "\"../base\"", "\"/tmp/libevil.so\""}},
      {"iterations", {"0", "-5", "1e12", "2.5", "\"10\"", "true", "99999999999999999999"}},
      {"rollouts", {"1", "100000", "-1", "null", "{}"}},
      {"noise", {"0", "-0.1", "1e308", "\"big\"", "[]"}},
      {"decay", {"0", "1.5", "-1", "false"}},
      {"rollout_seconds", {"0", "-1", "1e9", "\"6\""}},
      {"seed", {"-1", "1.5", "\"7\"", "18446744073709551616"}},
      {"initial", {"\"/etc/passwd\"", "\"../../etc/passwd\"", "\"weights/../../x.json\"", "\"no-such-file.json\"", "5",
                   "\"weights/morf/missing.json#ParameterSet\""}},
      {"scene", {"5", "\"\"", "[]"}},
      {"scene_params", {"5", "{\"h\": \"tall\"}", "[]"}},
      {"scene_ranges", {"5", "{\"h\": [1]}", "{\"h\": [2, 1]}", "{\"no_such_parameter\": [0, 1]}"}},
      {"params", {"5", "{\"no_such_param\": 1}", "[1,2]"}},
      {"robot", {"\"spot\"", "7"}},
      {"modules", {"\"obstacle\"", "[5]", "[\"/etc/passwd\"]"}},
      {"base", {"\"weights/morf/base.json\""}},
      {"unknown_key", {"1"}}};
  for (const auto& [field, values] : fields)
    for (const std::string& v : values) bad.push_back("{\"behaviour\": \"base\", \"" + field + "\": " + v + "}");
  for (const char* b : {"obstacle", "posture", "direction"})
    bad.push_back(std::string("{\"behaviour\": \"") + b + "\", \"base\": \"../../../etc/passwd\"}");
  while (bad.size() < 99) bad.push_back("{\"behaviour\": \"base\", \"iterations\": " + std::to_string(-int(bad.size())) + "}");
  bad.push_back("{\"behaviour\": \"base\", \"name\": \"" + std::string(2 << 20, 'x') + "\"}");  // 2 MB body
  REQUIRE(bad.size() == 100);

  for (const std::string& body : bad) {
    INFO("body: " << body.substr(0, 120));
    auto r = f.client->Post("/jobs", body, "application/json");
    REQUIRE(r);
    CHECK(r->status >= 400);
    CHECK(r->status < 500);
    const nlohmann::json answer = nlohmann::json::parse(r->body, nullptr, false);
    REQUIRE(answer.is_object());
    CHECK_FALSE(answer["error"].get<std::string>().empty());
  }
  CHECK(f.body(f.client->Get("/jobs"))["jobs"].empty());
  CHECK(std::filesystem::is_empty(f.dir.path() + "/weights"));
  CHECK(f.client->Post("/jobs", kJob, "application/json")->status == 201);  // still serving
}

TEST_CASE("http api: a 400 lists every bad field", "[http_api]") {
  Fixture f;
  auto r = f.client->Post("/jobs", R"({"behaviour": "base", "iterations": 0, "noise": -1, "colour": "red"})",
                          "application/json");
  REQUIRE(r->status == 400);
  const nlohmann::json problems = f.body(r)["problems"];
  REQUIRE(problems.size() == 3);
  CHECK(problems.dump().find("iterations") != std::string::npos);
  CHECK(problems.dump().find("noise") != std::string::npos);
  CHECK(problems.dump().find("colour") != std::string::npos);
}

TEST_CASE("http api: with a token, requests without it get 401", "[http_api]") {
  Fixture f("s3cret");
  CHECK(f.client->Get("/health")->status == 401);
  CHECK(f.client->Get("/jobs")->status == 401);
  CHECK(f.client->Post("/jobs", kJob, "application/json")->status == 401);
  httplib::Headers wrong = {{"Authorization", "Bearer s3cre"}};
  CHECK(f.client->Get("/jobs", wrong)->status == 401);
  f.client->set_bearer_token_auth("s3cret");
  CHECK(f.client->Get("/jobs")->status == 200);
  CHECK(f.client->Post("/jobs", kJob, "application/json")->status == 201);
}

TEST_CASE("http api: without a token only loopback addresses are accepted", "[http_api]") {
  test::TempDir dir("http");
  JobServiceOptions o;
  o.data_dir = dir.path();
  JobService service(o, test::plugins(), std::make_shared<test::FakeExecutor>());
  HttpApi open(service, "");
  CHECK_THROWS_WITH(open.bind("0.0.0.0", 0), Catch::Contains("without a token"));
  CHECK_THROWS_WITH(open.bind("192.168.1.10", 0), Catch::Contains("without a token"));
  CHECK(open.bind("127.0.0.1", 0) > 0);
  HttpApi guarded(service, "t");
  CHECK(guarded.bind("0.0.0.0", 0) > 0);  // with a token any address is allowed
  CHECK(is_loopback("localhost"));
  CHECK(is_loopback("::1"));
  CHECK_FALSE(is_loopback("128.0.0.1"));
}
