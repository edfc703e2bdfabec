#include <catch2/catch.hpp>

#include <thread>

#include "evaluation_test_support.h"
#include "server/execution/local_pool.h"
#include "server/jobs/eval_service.h"
// Last: httplib brings glibc's <resolv.h>, whose macros break the Eigen headers above.
#include "process_support.h"
#include "api_test_support.h"
#include "server/jobs/http_api.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

/// Job and evaluation services on a local pool behind the API, on a free loopback port.
struct Fixture {
  Fixture()
      : dir("eval-routes"),
        jobs(test::job_options(dir.path()), test::plugins(), std::make_shared<LocalPool>(test::plugins(), 2)),
        evals(eval_options(dir.path()), jobs),
        api(ApiServices{jobs, &evals}, "") {
    client = std::make_unique<httplib::Client>("127.0.0.1", port);
    REQUIRE(test::eventually([&] { return bool(client->Get("/health")); }));
  }
  static EvalServiceOptions eval_options(const std::string& d) {
    EvalServiceOptions o;
    o.data_dir = d;
    return o;
  }
  httplib::Result post(const std::string& path, const nlohmann::json& body) {
    return client->Post(path.c_str(), body.dump(), "application/json");
  }
  static nlohmann::json body(const httplib::Result& r) { return nlohmann::json::parse(r->body); }

  test::TempDir dir;
  JobService jobs;
  EvalService evals;
  HttpApi api;
  test::Serving serving{api};
  int port = serving.port();
  std::unique_ptr<httplib::Client> client;
};

}  // namespace

TEST_CASE("eval routes: submit a plan, follow it, fetch its reports, delete it", "[eval_routes]") {
  Fixture f;
  const auto created = f.post("/evals?path=plans%2Ftree.json", test::tree_plan());
  REQUIRE(created->status == 201);
  const std::string id = Fixture::body(created)["id"];
  CHECK(is_id(IdKind::eval, id));
  REQUIRE(test::eventually([&] { return Fixture::body(f.client->Get(("/evals/" + id).c_str()))["state"] == "done"; },
                           30000ms));
  const nlohmann::json e = Fixture::body(f.client->Get(("/evals/" + id).c_str()));
  CHECK(e["done"] == 12);
  CHECK(e["total"] == 12);
  CHECK(e["name"] == "tree");
  CHECK(e["report"]["csv"] == "/evals/" + id + "/report.csv");
  const nlohmann::json listed = Fixture::body(f.client->Get("/evals"));
  REQUIRE(listed["evals"].size() == 1);
  CHECK(listed["evals"][0]["id"] == id);

  const auto report = f.client->Get(("/evals/" + id + "/report.json").c_str());
  REQUIRE(report->status == 200);
  CHECK(report->get_header_value("Content-Type") == "application/json");
  CHECK(report->body == test::read_text(f.dir.path() + "/evals/" + id + "/report.json"));
  CHECK(Fixture::body(report)["plan"]["path"] == "plans/tree.json");  // the name the client gave
  const auto csv = f.client->Get(("/evals/" + id + "/report.csv").c_str());
  REQUIRE(csv->status == 200);
  CHECK_THAT(csv->get_header_value("Content-Type"), Catch::Contains("text/csv"));
  const std::string replay = Fixture::body(report)["recordings"][0]["replay"];
  CHECK(f.client->Get(("/evals/" + id + "/" + replay).c_str())->status == 200);
  CHECK(f.client->Get(("/evals/" + id + "/recordings/other.json").c_str())->status == 404);
  CHECK(f.client->Get(("/evals/" + id + "/locomod.db").c_str())->status == 404);

  const auto deleted = f.client->Delete(("/evals/" + id).c_str(), "", "application/json");
  REQUIRE(deleted->status == 200);
  CHECK(Fixture::body(deleted)["deleted"] == id);
  CHECK(f.client->Get(("/evals/" + id).c_str())->status == 404);
  CHECK(f.client->Get(("/evals/" + id + "/report.json").c_str())->status == 404);
}

TEST_CASE("eval routes: bad plans and requests get 400 naming the field, unknown ids 404", "[eval_routes]") {
  Fixture f;
  nlohmann::json plan = test::tree_plan();
  plan["cases"][0]["seconds"] = "long";
  const auto bad = f.post("/evals", plan);
  REQUIRE(bad->status == 400);
  CHECK(Fixture::body(bad)["error"] == "invalid evaluation plan");
  CHECK_THAT(Fixture::body(bad)["problems"][0].get<std::string>(), Catch::Contains("field 'cases[0].seconds'"));
  plan = test::tree_plan();
  plan["controller"] = "../../etc/passwd";
  CHECK_THAT(Fixture::body(f.post("/evals", plan))["problems"][0].get<std::string>(),
             Catch::Contains("field 'controller'") && Catch::Contains("no file"));
  CHECK(f.client->Post("/evals", "{not json", "application/json")->status == 400);
  const auto bad_path = f.post("/evals?path=%01", test::tree_plan());
  REQUIRE(bad_path->status == 400);
  CHECK_THAT(Fixture::body(bad_path)["problems"][0].get<std::string>(), Catch::Contains("query 'path'"));

  CHECK(f.client->Get("/evals/0123456789abcdef")->status == 404);
  CHECK(f.client->Get("/evals/..%2f..%2fetc")->status == 404);
  CHECK(f.client->Post("/evals/0123456789abcdef/cancel", "", "application/json")->status == 404);
  CHECK(f.client->Delete("/evals/0123456789abcdef", "", "application/json")->status == 404);
  CHECK(f.post("/jobs/0123456789abcdef/evaluate", {{"plan", test::tree_plan()}})->status == 404);
  CHECK(Fixture::body(f.client->Get("/evals"))["evals"].empty());
}

TEST_CASE("eval routes: evaluate a job's best weights with a plan named by its path", "[eval_routes]") {
  Fixture f;
  const auto job = f.post("/jobs", {{"behaviour", "base"}, {"iterations", 1}, {"rollouts", 2}, {"rollout_seconds", 0.5}});
  REQUIRE(job->status == 201);
  const std::string id = Fixture::body(job)["id"];
  REQUIRE(test::eventually([&] { return f.jobs.get(id)->status == JobStatus::done; }, 30000ms));
  const std::string at = "/jobs/" + id + "/evaluate";
  const auto missing = f.post(at, {{"plans", "plans/base_walk.json"}});
  REQUIRE(missing->status == 400);
  CHECK_THAT(Fixture::body(missing)["problems"][0].get<std::string>(), Catch::Contains("\"plan\""));
  const auto outside = f.post(at, {{"plan", "README.md"}});
  REQUIRE(outside->status == 400);
  CHECK_THAT(Fixture::body(outside)["problems"][0].get<std::string>(), Catch::Contains("field 'plan'"));

  const auto evaluated = f.post(at, {{"plan", "plans/base_walk.json"}});
  REQUIRE(evaluated->status == 201);
  const std::string eval = Fixture::body(evaluated)["id"];
  const auto cancelled = f.client->Post(("/evals/" + eval + "/cancel").c_str(), "", "application/json");
  REQUIRE(cancelled->status == 200);
  const std::string state = Fixture::body(cancelled)["state"];
  CHECK((state == "cancelled" || state == "done"));  // a short plan may be through already
}

TEST_CASE("eval routes: an API given no evaluation service has no /evals", "[eval_routes]") {
  test::TempDir dir("eval-routes");
  JobService jobs(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  HttpApi api(jobs, "");
  const int port = api.bind("127.0.0.1", 0);
  std::thread serving([&] { api.serve(); });
  httplib::Client client("127.0.0.1", port);
  REQUIRE(test::eventually([&] { return bool(client.Get("/health")); }));
  const auto r = client.Get("/evals");
  CHECK(r->status == 404);
  CHECK(nlohmann::json::parse(r->body)["error"] == "no such route");
  api.stop();
  serving.join();
}

TEST_CASE("eval routes: a plan whose sweep makes 9.8 million rollouts is refused by its count, naming the case",
          "[eval_routes]") {
  Fixture f;
  // The audit's 3 kB plan, with parameters no scene has: a server that built the sweep before
  // counting it would answer about those (or die of memory); this one counts first.
  nlohmann::json plan = test::tree_plan();
  nlohmann::json set = nlohmann::json::object();
  for (const char* p : {"a", "b", "c", "d"})
    for (int i = 0; i < 56; ++i) set[p].push_back(0.001 * i);
  plan["cases"] = {{{"scene", "obstacle"}, {"seeds", {1}}, {"set", set}}};
  CHECK(plan.dump().size() < 4000);
  const auto r = f.post("/evals", plan);
  REQUIRE(r->status == 400);
  const nlohmann::json b = Fixture::body(r);
  REQUIRE(b["problems"].size() == 1);
  CHECK_THAT(b["problems"][0].get<std::string>(),
             Catch::Contains("field 'cases[0]': 2 controllers x 9834496 sweep points x 1 seeds = 19668992 rollouts"));
  CHECK(Fixture::body(f.client->Get("/evals"))["evals"].empty());
}
