#include <catch2/catch.hpp>

#include <httplib.h>

#include "api_test_support.h"
#include "server/jobs/http_api.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

/// A job service on a fake executor behind the API on a free loopback port.
struct Fixture {
  Fixture()
      : dir("job-routes"),
        service(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>()),
        api(service, "") {
    REQUIRE(test::eventually([&] { return bool(client.Get("/health")); }));
  }
  nlohmann::json answer(const httplib::Result& r, int status) {
    REQUIRE(r);
    CHECK(r->status == status);
    return nlohmann::json::parse(r->body);
  }
  std::string submit(const std::string& name, int seed) {
    return answer(client.Post("/jobs", nlohmann::json{{"behaviour", "base"}, {"iterations", 2}, {"rollouts", 2},
                                                      {"seed", seed}, {"name", name}}.dump(), "application/json"), 201)["id"];
  }

  test::TempDir dir;
  JobService service;
  HttpApi api;
  test::Serving serving{api};
  httplib::Client client{"127.0.0.1", serving.port()};
};

std::vector<std::string> names(const nlohmann::json& page) {
  std::vector<std::string> out;
  for (const auto& j : page["jobs"]) out.push_back(j["name"]);
  return out;
}

}  // namespace

TEST_CASE("job routes: GET /jobs filters, searches, sorts and pages, with the total", "[job_routes]") {
  Fixture f;
  for (const auto& [name, seed] : {std::pair{"sweep-a", 1}, {"sweep-b", 2}, {"other", 3}}) f.submit(name, seed);
  REQUIRE(test::eventually([&] { return f.answer(f.client.Get("/jobs?state=done"), 200)["total"] == 3; }));
  using V = std::vector<std::string>;
  CHECK(names(f.answer(f.client.Get("/jobs"), 200)) == V{"sweep-a", "sweep-b", "other"});
  CHECK(names(f.answer(f.client.Get("/jobs?sort=-name"), 200)) == V{"sweep-b", "sweep-a", "other"});
  const nlohmann::json page = f.answer(f.client.Get("/jobs?q=sweep&sort=-created&limit=1"), 200);
  CHECK(names(page) == V{"sweep-b"});
  CHECK(page["total"] == 2);
  CHECK(names(f.answer(f.client.Get("/jobs?q=sweep&sort=-created&limit=1&offset=1"), 200)) == V{"sweep-a"});
  CHECK(f.answer(f.client.Get("/jobs?behaviour=obstacle"), 200)["total"] == 0);
  CHECK(f.answer(f.client.Get("/jobs?robot=morf&behaviour=base"), 200)["total"] == 3);
  CHECK(f.answer(f.client.Get("/jobs?state=running"), 200)["jobs"].empty());
  CHECK(f.answer(f.client.Get("/jobs?campaign=campaign-0123456789abcdef"), 200)["total"] == 0);
  CHECK(f.answer(f.client.Get("/jobs?sort=colour"), 400)["error"].get<std::string>().find("parameter 'sort'") == 0);
  CHECK(f.answer(f.client.Get("/jobs?state=paused"), 400)["error"].get<std::string>().find("parameter 'state'") == 0);
}

TEST_CASE("job routes: PATCH /jobs/{id} sets notes and tags, GET /jobs?tag= finds them, bad fields are named",
          "[job_routes]") {
  Fixture f;
  const std::string a = f.submit("a", 1), b = f.submit("b", 2);
  const nlohmann::json patched =
      f.answer(f.client.Patch("/jobs/" + a, R"({"notes": "sigma too high?", "tags": ["sweep", "baseline"]})",
                              "application/json"),
               200);
  CHECK(patched["id"] == a);
  CHECK(patched["notes"] == "sigma too high?");
  CHECK(patched["tags"] == nlohmann::json{"baseline", "sweep"});
  CHECK(f.answer(f.client.Patch("/jobs/" + b, R"({"tags": ["sweep"]})", "application/json"), 200)["notes"] == "");
  CHECK(f.answer(f.client.Get("/jobs?tag=sweep"), 200)["total"] == 2);
  CHECK(f.answer(f.client.Get("/jobs?tag=baseline"), 200)["jobs"][0]["id"] == a);
  CHECK(f.answer(f.client.Get("/jobs?q=too%20high"), 200)["jobs"][0]["id"] == a);
  // Notes alone keep the tags.
  CHECK(f.answer(f.client.Patch("/jobs/" + a, R"({"notes": ""})", "application/json"), 200)["tags"].size() == 2);

  const nlohmann::json bad = f.answer(
      f.client.Patch("/jobs/" + a, R"({"notes": 3, "tags": ["ok", "a,b", ""], "colour": 1})", "application/json"), 400);
  CHECK(bad["problems"] == nlohmann::json{"field 'colour': unknown (known: notes, tags)",
                                          "field 'notes': a string of at most 10000 bytes",
                                          "field 'tags[1]': a tag is 1 to 64 bytes without a comma",
                                          "field 'tags[2]': a tag is 1 to 64 bytes without a comma"});
  CHECK(f.answer(f.client.Get("/jobs/" + a), 200)["tags"].size() == 2);  // nothing of the bad one stored
  CHECK(f.answer(f.client.Patch("/jobs/job-ffffffffffffffff", R"({"notes": "x"})", "application/json"), 404)["error"] ==
        "no job 'job-ffffffffffffffff'");
  CHECK(f.answer(f.client.Patch("/jobs", R"({"notes": "x"})", "application/json"), 405)["error"] == "method not allowed");
}

TEST_CASE("job routes: GET /jobs/{id}/log answers the job's log lines, a 404 for no such job", "[job_routes]") {
  Fixture f;
  const std::string id = f.submit("logged", 1);
  REQUIRE(test::eventually([&] { return f.answer(f.client.Get("/jobs/" + id), 200)["state"] == "done"; }));
  const nlohmann::json log = f.answer(f.client.Get("/jobs/" + id + "/log"), 200);
  CHECK(log["id"] == id);
  REQUIRE(log["lines"].size() == 5);  // submitted, training, 2 iterations, done
  CHECK(log["lines"][0]["text"].get<std::string>().rfind("submitted: base on ", 0) == 0);
  CHECK(log["lines"][4]["text"] == "done after 2 iterations");
  CHECK(log["lines"][4]["level"] == "info");
  CHECK(log["lines"][4]["time"].get<double>() >= log["lines"][0]["time"].get<double>());
  CHECK(f.answer(f.client.Get("/jobs/job-0123456789abcdef/log"), 404)["error"].get<std::string>().find("job-0123456789abcdef") !=
        std::string::npos);
}

TEST_CASE("job routes: POST /jobs/check answers every problem of a file and stores nothing", "[job_routes]") {
  Fixture f;
  const nlohmann::json bad = f.answer(f.client.Post("/jobs/check", R"({"behaviour": "base", "rollouts": 0, "scene": "nowhere"})",
                                                    "application/json"), 200);
  CHECK(bad["ok"] == false);
  REQUIRE(bad["problems"].size() == 2);
  CHECK(bad["problems"][0].get<std::string>().rfind("field 'rollouts'", 0) == 0);
  CHECK(bad["problems"][1].get<std::string>().rfind("field 'scene'", 0) == 0);
  CHECK(bad["unchecked"].empty());
  const nlohmann::json good = f.answer(f.client.Post("/jobs/check", R"({"behaviour": "base", "iterations": 2})",
                                                     "application/json"), 200);
  CHECK(good == nlohmann::json::parse(R"({"ok": true, "problems": [], "unchecked": []})"));
  CHECK(f.answer(f.client.Post("/jobs/check", "[1,", "application/json"), 400).contains("error"));
  CHECK(f.answer(f.client.Get("/jobs"), 200)["total"] == 0);
}
