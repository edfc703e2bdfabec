// Host and Origin checks through the API (issue 28, finding 6): a page rebinding its name to
// 127.0.0.1 reads nothing, and a cross-site form or text/plain POST submits nothing.
#include <catch2/catch.hpp>

#include <httplib.h>

#include "api_test_support.h"
#include "raw_http_support.h"
#include "server/jobs/http_api.h"
#include "server/jobs/request_origin_check.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

struct Fixture {
  explicit Fixture(std::vector<std::string> names = {})
      : dir("origin"),
        service(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>()),
        api(service, "", HttpOptions{{}, std::move(names)}) {}
  /// The status of `request` (its head lines after the request line, then `body`).
  int status(const std::string& method, const std::string& path, const std::string& headers,
             const std::string& body = "") {
    test::RawConnection c(port);
    c.send(method + " " + path + " HTTP/1.1\r\n" + headers + "Content-Length: " + std::to_string(body.size()) +
           "\r\n\r\n" + body);
    return c.read_answer(20s).status;
  }
  std::string host() const { return "Host: 127.0.0.1:" + std::to_string(port) + "\r\n"; }

  test::TempDir dir;
  JobService service;
  HttpApi api;
  test::Serving serving{api};
  int port = serving.port();
};

const std::string kJob = R"({"behaviour": "base", "iterations": 2, "rollouts": 2})";
const std::string kJson = "Content-Type: application/json\r\n";

}  // namespace

TEST_CASE("origin: a Host that is not loopback or allowed gets 421, whatever the route", "[request_origin_check]") {
  Fixture f({"trainer.lab"});
  for (const std::string path : {"/jobs", "/health", "/", "/plugins"}) {
    INFO(path);
    CHECK(f.status("GET", path, "Host: attacker.example\r\n") == 421);
    CHECK(f.status("GET", path, "Host: 127.attacker.example:80\r\n") == 421);
  }
  CHECK(f.status("GET", "/jobs", "") == 400);  // no Host at all
  CHECK(f.status("GET", "/jobs", f.host() + f.host()) == 400);
  for (const std::string host : {"127.0.0.1", "127.0.0.1:1", "localhost:8080", "LocalHost", "[::1]:8080", "[::1]",
                                 "127.3.4.5", "trainer.lab:8080", "TRAINER.lab"}) {
    INFO(host);
    CHECK(f.status("GET", "/jobs", "Host: " + host + "\r\n") == 200);
  }
  CHECK(f.status("POST", "/jobs", "Host: attacker.example\r\n" + kJson, kJob) == 421);
  CHECK(f.service.list().empty());
}

TEST_CASE("origin: a change needs application/json and a matching Origin", "[request_origin_check]") {
  Fixture f;
  for (const std::string type : {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=b",
                                 "application/jsonp", ""}) {
    INFO(type);
    const std::string header = type.empty() ? "" : "Content-Type: " + type + "\r\n";
    CHECK(f.status("POST", "/jobs", f.host() + header, kJob) == 415);
    CHECK(f.status("POST", "/jobs/0123456789abcdef/cancel", f.host() + header) == 415);
    CHECK(f.status("DELETE", "/jobs/0123456789abcdef", f.host() + header) == 415);
  }
  for (const std::string origin : {"http://attacker.example", "null", "http://127.0.0.1:1", "https://127.0.0.1",
                                   "file://"}) {
    INFO(origin);
    CHECK(f.status("POST", "/jobs", f.host() + kJson + "Origin: " + origin + "\r\n", kJob) == 403);
  }
  CHECK(f.service.list().empty());
  const std::string own = "Origin: http://127.0.0.1:" + std::to_string(f.port) + "\r\n";
  CHECK(f.status("POST", "/jobs", f.host() + kJson + own, kJob) == 201);
  CHECK(f.status("POST", "/jobs", f.host() + "Content-Type: Application/JSON; charset=utf-8\r\n", kJob) == 201);
  CHECK(f.status("POST", "/jobs", f.host() + kJson, kJob) == 201);  // no Origin: not a browser's cross-site request
  CHECK(f.service.list().size() == 3);
  // Reading needs neither.
  CHECK(f.status("GET", "/jobs", f.host() + "Origin: http://attacker.example\r\n") == 200);
}

TEST_CASE("origin: httplib's client, as the CLI uses it, passes the checks", "[request_origin_check]") {
  Fixture f;
  httplib::Client c("127.0.0.1", f.port);
  const httplib::Result r = c.Post("/jobs", kJob, "application/json");
  REQUIRE(r);
  REQUIRE(r->status == 201);
  const std::string id = nlohmann::json::parse(r->body)["id"];
  CHECK(c.Post(("/jobs/" + id + "/cancel").c_str(), "", "application/json")->status == 200);
  CHECK(c.Delete(("/jobs/" + id).c_str(), "", "application/json")->status == 200);
}

TEST_CASE("origin: loopback means an address, not a name that starts like one", "[request_origin_check]") {
  CHECK(is_loopback("127.0.0.1"));
  CHECK(is_loopback("127.255.0.9"));
  CHECK(is_loopback("::1"));
  CHECK(is_loopback("localhost"));
  CHECK_FALSE(is_loopback("127.attacker.example"));
  CHECK_FALSE(is_loopback("128.0.0.1"));
  CHECK_FALSE(is_loopback("localhost.attacker.example"));
  CHECK_FALSE(is_loopback(""));
}
