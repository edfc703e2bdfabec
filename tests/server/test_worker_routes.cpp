#include <catch2/catch.hpp>

#include <httplib.h>

#include <atomic>
#include <thread>

#include "api_test_support.h"
#include "server/jobs/http_api.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

struct Fixture {
  explicit Fixture(std::function<nlohmann::json()> heartbeats)
      : dir("workers"), service(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>()),
        api(services(service, std::move(heartbeats)), "") {
    REQUIRE(test::eventually([&] { return bool(client().Get("/health")); }));
  }
  static ApiServices services(JobService& jobs, std::function<nlohmann::json()> heartbeats) {
    ApiServices s{jobs};
    s.worker_heartbeats = std::move(heartbeats);
    return s;
  }
  httplib::Client client() const { return httplib::Client("127.0.0.1", port); }
  test::TempDir dir;
  JobService service;
  HttpApi api;
  test::Serving serving{api};
  int port = serving.port();
};

}  // namespace

TEST_CASE("worker routes: a local pool has no workers with heartbeats, only its threads", "[worker_routes]") {
  Fixture f(nullptr);
  const auto r = f.client().Get("/workers");
  REQUIRE(r->status == 200);
  const nlohmann::json body = nlohmann::json::parse(r->body);
  CHECK(body["executor"] == "local");
  CHECK(body["threads"] == 1);  // the fake executor's
  CHECK(body["workers"].empty());
}

TEST_CASE("worker routes: with heartbeats, the workers as they report, or a 503 when they cannot be read", "[worker_routes]") {
  std::atomic<bool> reachable{true};
  Fixture f([&reachable] {
    if (!reachable) throw std::runtime_error("redis://127.0.0.1:1: connection refused");
    return nlohmann::json::array({{{"name", "w1"}, {"last_seen", 1.5e9}, {"alive", true}}});
  });
  nlohmann::json body = nlohmann::json::parse(f.client().Get("/workers")->body);
  CHECK(body["executor"] == "redis");
  REQUIRE(body["workers"].size() == 1);
  CHECK(body["workers"][0]["name"] == "w1");
  reachable = false;
  const auto r = f.client().Get("/workers");
  CHECK(r->status == 503);
  CHECK(nlohmann::json::parse(r->body)["error"].get<std::string>().find("connection refused") != std::string::npos);
}
