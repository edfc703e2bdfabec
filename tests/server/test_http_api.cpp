#include <catch2/catch.hpp>

#include <zlib.h>

#include <filesystem>

#include <httplib.h>

#include "raw_http_support.h"
#include "api_test_support.h"
#include "server/jobs/http_api.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

/// A service on a fake executor behind an API on a free loopback port, served by a thread.
struct Fixture {
  explicit Fixture(const std::string& token = "",
                   std::shared_ptr<Executor> executor = std::make_shared<test::FakeExecutor>())
      : dir("http"), service(test::job_options(dir.path()), test::plugins(), std::move(executor)), api(service, token) {
    client = std::make_unique<httplib::Client>("127.0.0.1", port);
    REQUIRE(test::eventually([&] { return bool(client->Get("/health")); }));
  }
  nlohmann::json body(const httplib::Result& r) { return nlohmann::json::parse(r->body); }

  test::TempDir dir;
  JobService service;
  HttpApi api;
  test::Serving serving{api};
  int port = serving.port();
  std::unique_ptr<httplib::Client> client;
};

const std::string kJob = R"({"behaviour": "base", "iterations": 5, "rollouts": 3, "seed": 4})";

/// A valid base job file of about `bytes` bytes, most of them its name.
/// A valid job of about `bytes` bytes: the padding is white space, which JSON allows anywhere.
/// Build big requests before connecting: on a loaded machine building 40 MB can outlast the
/// server's 3 s read timeout, which then closes the idle connection.
std::string big_job(size_t bytes) {
  return R"({"behaviour": "base", "iterations": 5, "rollouts": 3,)" + std::string(bytes, ' ') + R"("name": "big"})";
}

/// Fails every job with a message that is not UTF-8, like an OS error naming a Latin-1 file.
class FailingExecutor : public Executor {
 public:
  std::vector<RolloutOutcome> run(const std::string&, const RolloutJob&, const std::vector<RolloutTask>&,
                                  const std::atomic<bool>*) override {
    throw std::runtime_error("cannot open /tmp/sc\xe8ne.json");
  }
  void forget(const std::string&) override {}
  int workers() const override { return 1; }
};

/// `data` gzip-compressed, for Content-Encoding: gzip.
std::string gzip(const std::string& data) {
  z_stream z{};
  deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);  // +16: gzip framing
  std::string out(deflateBound(&z, data.size()), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = uInt(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

/// The answer is a JSON object with a non-empty "error" string (parsed strictly: valid UTF-8).
bool is_json_error(const std::string& body) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  return j.is_object() && j.contains("error") && j["error"].is_string() && !j["error"].get<std::string>().empty();
}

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
  CHECK(job["robot"] == "morf");
  CHECK(f.body(f.client->Get("/jobs"))["jobs"].size() == 1);
  const nlohmann::json definition = f.body(f.client->Get(("/jobs/" + id + "/job").c_str()));
  CHECK(definition["id"] == id);
  CHECK(definition["submitted"] == nlohmann::json::parse(kJob));
  CHECK(definition["job"]["rollouts"] == 3);
  CHECK(f.client->Get("/jobs/0000000000000000/job")->status == 404);
  CHECK(f.body(f.client->Get(("/jobs/" + id + "/curve").c_str()))["curve"].size() == 5);
  for (const char* kind : {"latest", "best_mean", "best_max"}) {
    auto w = f.client->Get(("/jobs/" + id + "/weights/" + kind).c_str());
    REQUIRE(w->status == 200);
    CHECK(f.body(w)["weights"].size() == 60);
  }
  CHECK(f.client->Get(("/jobs/" + id + "/weights/other").c_str())->status == 404);
  const httplib::Result held = f.client->Get(("/jobs/" + id + "/weights/best_holdout").c_str());
  CHECK(held->status == 404);  // the job has no held-out seeds
  CHECK_THAT(held->body, Catch::Contains("no best_holdout weights"));
  CHECK(f.client->Get("/jobs/0000000000000000")->status == 404);
  CHECK(f.client->Post(("/jobs/" + id + "/cancel").c_str(), "", "application/json")->status == 200);
  CHECK(f.body(f.client->Get(("/jobs/" + id).c_str()))["state"] == "done");  // too late to cancel
  CHECK(f.client->Delete(("/jobs/" + id).c_str(), "", "application/json")->status == 200);
  CHECK(f.client->Get(("/jobs/" + id).c_str())->status == 404);
  CHECK(f.client->Delete(("/jobs/" + id).c_str(), "", "application/json")->status == 404);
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

TEST_CASE("http api: deep or framed-wrong bodies get a quick 400 and the server keeps serving", "[http_api]") {
  Fixture f;
  // 100,000 nested brackets in params killed the server (a recursive copy of the parsed body).
  const std::string deep = "{\"behaviour\": \"base\", \"params\": " + std::string(100000, '[') +
                           std::string(100000, ']') + "}";
  auto r = f.client->Post("/jobs", deep, "application/json");
  REQUIRE(r);
  CHECK(r->status == 400);
  CHECK_THAT(f.body(r)["error"].get<std::string>(), Catch::Contains("nested deeper than 64"));
  // httplib took "-1" for a huge length and waited 3 s for the body before a 413.
  for (const std::string length : {"-1", "1e9", "12abc", ""}) {
    test::RawConnection c(f.port);
    c.send("POST /jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: " + length +
           "\r\n\r\n{}");
    // Refused on its head: a server that waited for the body would end the wait with 408.
    CHECK(c.read_answer(std::chrono::seconds(30)).status == 400);
  }
  CHECK(f.body(f.client->Get("/jobs"))["jobs"].empty());
  CHECK(f.client->Get("/health")->status == 200);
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

TEST_CASE("http api: ids and weight kinds that are not UTF-8 get a JSON 404 that does not echo them", "[http_api]") {
  Fixture f;
  const std::string id = f.body(f.client->Post("/jobs", kJob, "application/json"))["id"];
  REQUIRE(test::eventually([&] { return f.body(f.client->Get(("/jobs/" + id).c_str()))["state"] == "done"; }));
  const std::vector<std::pair<std::string, std::string>> segments = {
      {"%ff", "\xff"}, {"%80", "\x80"}, {"%c0%af", "\xc0\xaf"}, {"%ed%a0%80", "\xed\xa0\x80"}};
  for (const auto& [encoded, raw] : segments) {
    const std::vector<std::pair<std::string, std::string>> requests = {
        {"GET", "/jobs/" + encoded},
        {"GET", "/jobs/" + encoded + "/curve"},
        {"GET", "/jobs/" + encoded + "/weights/latest"},
        {"GET", "/jobs/x/weights/" + encoded},
        {"GET", "/jobs/" + id + "/weights/" + encoded},
        {"POST", "/jobs/" + encoded + "/cancel"},
        {"DELETE", "/jobs/" + encoded}};
    for (const auto& [method, path] : requests) {
      INFO(method << " " << path);
      const httplib::Result r = method == "GET"    ? f.client->Get(path.c_str())
                                : method == "POST" ? f.client->Post(path.c_str(), "", "application/json")
                                                   : f.client->Delete(path.c_str(), "", "application/json");
      REQUIRE(r);
      CHECK(r->status == 404);
      CHECK(is_json_error(r->body));
      CHECK(r->body.find(raw) == std::string::npos);
    }
  }
  // Ids outside the id alphabet are refused before use and not echoed either; a long one stays
  // a short answer, one longer than httplib's request line limit a JSON 414.
  for (const std::string& other : {std::string("nope"), std::string(8000, 'a'), id + "0", "%00" + id.substr(1)}) {
    INFO(other.substr(0, 40));
    const httplib::Result r = f.client->Get(("/jobs/" + other).c_str());
    REQUIRE(r);
    CHECK(r->status == 404);
    CHECK(is_json_error(r->body));
    CHECK(r->body.size() < 200);
  }
  const httplib::Result huge = f.client->Get(("/jobs/" + std::string(9000, 'a')).c_str());
  REQUIRE(huge);
  CHECK(huge->status == 414);
  CHECK(is_json_error(huge->body));
  CHECK(f.client->Get(("/jobs/" + id).c_str())->status == 200);  // a good id still works
}

TEST_CASE("http api: a job error that is not UTF-8 is reported, not turned into a 500", "[http_api]") {
  Fixture f("", std::make_shared<FailingExecutor>());
  const std::string id = f.body(f.client->Post("/jobs", kJob, "application/json"))["id"];
  REQUIRE(test::eventually([&] { return f.service.get(id)->status == JobStatus::failed; }));
  const httplib::Result job = f.client->Get(("/jobs/" + id).c_str());
  REQUIRE(job);
  CHECK(job->status == 200);
  CHECK(f.body(job)["error"].get<std::string>().find("cannot open /tmp/sc") == 0);
  const httplib::Result all = f.client->Get("/jobs");
  REQUIRE(all);
  CHECK(all->status == 200);
}

TEST_CASE("http api: a server-side failure answers a JSON 500 without details or file names", "[http_api]") {
  Fixture f;
  const std::string id = f.body(f.client->Post("/jobs", kJob, "application/json"))["id"];
  REQUIRE(test::eventually([&] { return f.body(f.client->Get(("/jobs/" + id).c_str()))["state"] == "done"; }));
  // A symlink loop where the job's weight folder was: the file check throws, naming the path.
  const std::string folder = f.dir.path() + "/weights/" + id;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directory_symlink(folder, folder);
  const httplib::Result r = f.client->Get(("/jobs/" + id + "/weights/latest").c_str());
  REQUIRE(r);
  CHECK(r->status == 500);
  REQUIRE(is_json_error(r->body));
  CHECK(f.body(r)["error"] == "internal error");
  CHECK(r->body.find(f.dir.path()) == std::string::npos);
  CHECK(r->body.find("weights") == std::string::npos);
}

TEST_CASE("http api: bodies over 1 MiB get 413 however they are framed, and nothing is stored", "[http_api]") {
  Fixture f;
  SECTION("chunked: 5 MB, and the connection stays usable") {
    const std::string request = test::chunked_post("/jobs", big_job(5'000'000));
    test::RawConnection c(f.port);
    REQUIRE(c.send(request));
    const test::RawAnswer a = c.read_answer(std::chrono::seconds(20));
    CHECK(a.status == 413);
    CHECK(is_json_error(a.body));
    REQUIRE(c.send("GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    CHECK(c.read_answer(std::chrono::seconds(10)).status == 200);
  }
  SECTION("chunked: 40 MB, to POST /jobs, to a cancel and to no route") {
    for (const std::string path : {"/jobs", "/jobs/0123456789abcdef/cancel", "/no/such/route"}) {
      INFO(path);
      const std::string request = test::chunked_post(path, big_job(40'000'000), 1 << 20);
      test::RawConnection c(f.port);
      c.send(request);
      const test::RawAnswer a = c.read_answer(std::chrono::seconds(30));
      CHECK(a.status == 413);
      CHECK(is_json_error(a.body));
    }
  }
  SECTION("no length, the client then shutting down its sending side") {
    const std::string request =
        "POST /jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n\r\n" + big_job(3'000'000);
    test::RawConnection c(f.port);
    REQUIRE(c.send(request));
    c.finish_sending();
    // httplib takes a half-closed client for gone and answers nothing; the connection's end
    // shows that the request is over, what is stored whether it was refused.
    c.read_answer(std::chrono::seconds(20));
    CHECK(f.body(f.client->Get("/jobs"))["jobs"].empty());
  }
  SECTION("gzip: 50 kB that inflate to 50 MB") {
    const std::string bomb = gzip(big_job(50'000'000));
    REQUIRE(bomb.size() < 100'000);
    const httplib::Result r = f.client->Post("/jobs", {{"Content-Encoding", "gzip"}}, bomb, "application/json");
    REQUIRE(r);
    CHECK(r->status == 413);
    CHECK(is_json_error(r->body));
  }
  SECTION("multipart, chunked: a 2 MB part is not JSON, refused before it is read") {
    const std::string body = "--b\r\nContent-Disposition: form-data; name=\"job\"\r\n\r\n" + big_job(2'000'000) +
                             "\r\n--b--\r\n";
    const std::string request = test::chunked_post("/jobs", body, 65536, "multipart/form-data; boundary=b");
    test::RawConnection c(f.port);
    c.send(request);
    const test::RawAnswer a = c.read_answer(std::chrono::seconds(20));
    CHECK(a.status == 415);
    CHECK(is_json_error(a.body));
  }
  CHECK(f.body(f.client->Get("/jobs"))["jobs"].empty());
  CHECK(std::filesystem::is_empty(f.dir.path() + "/weights"));
  // Within the limit every framing is still accepted.
  const std::string request = test::chunked_post("/jobs", big_job(500'000), 4096);
  test::RawConnection c(f.port);
  REQUIRE(c.send(request));
  CHECK(c.read_answer(std::chrono::seconds(10)).status == 201);
  CHECK(f.client->Post("/jobs", {{"Content-Encoding", "gzip"}}, gzip(kJob), "application/json")->status == 201);
  const httplib::MultipartFormDataItems upload = {{"job", kJob, "job.json", "application/json"}};
  CHECK(f.client->Post("/jobs", upload)->status == 415);  // a form, as any web page may send
}

TEST_CASE("http api: methods without a route get 405 at once, their body unread", "[http_api]") {
  Fixture f;
  for (const std::string method : {"PUT", "PATCH", "PRI", "OPTIONS"}) {
    INFO(method);
    test::RawConnection c(f.port);
    // The first chunk of a body that never ends: reading it would wait for the read timeout.
    REQUIRE(c.send(method + " /jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\n1000\r\n" +
                   std::string(4096, 'x') + "\r\n"));
    const test::RawAnswer a = c.read_answer(std::chrono::seconds(2));
    CHECK(a.status == 405);
    CHECK(is_json_error(a.body));
  }
}

TEST_CASE("http api: a burst of connections is queued until the server accepts them", "[http_api]") {
  test::TempDir dir("http");
  JobService service(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  HttpApi api(service, "");
  const int port = api.bind("127.0.0.1", 0);  // bound, not serving: nothing accepts
  // With a short queue a connect blocks while the kernel drops its SYN: this one gives up at 2 s.
  std::vector<std::unique_ptr<test::RawConnection>> queued;
  for (int i = 0; i < 64; ++i) REQUIRE_NOTHROW(queued.push_back(std::make_unique<test::RawConnection>(port, 2s)));
}

TEST_CASE("http api: 64 half-open connections leave /health answering", "[http_api]") {
  Fixture f;
  std::vector<std::unique_ptr<test::RawConnection>> stalled;
  for (int i = 0; i < 64; ++i) {
    stalled.push_back(std::make_unique<test::RawConnection>(f.port));
    REQUIRE(stalled.back()->send(test::kHalfOpenRequest));
  }
  httplib::Client fresh("127.0.0.1", f.port);
  // Within the 10 s the half-open heads may take: a server whose threads they held would answer
  // only once they are cut (bench_http measures how fast it answers: a few ms).
  fresh.set_connection_timeout(std::chrono::seconds(8));
  fresh.set_read_timeout(std::chrono::seconds(8));
  const httplib::Result r = fresh.Get("/health");
  REQUIRE(r);
  CHECK(r->status == 200);
}

TEST_CASE("http api: Range headers are ignored, the answer is the whole JSON", "[http_api]") {
  Fixture f;
  const std::string plugins = f.client->Get("/plugins")->body;
  std::string many = "bytes=0-";
  for (int i = 0; i < 100; ++i) many += ",0-";
  for (const std::string& range : {many, std::string("bytes=1000-2000"), std::string("bytes=-5")}) {
    INFO(range.substr(0, 20));
    const httplib::Result r = f.client->Get("/plugins", {{"Range", range}});
    REQUIRE(r);
    CHECK(r->status == 200);
    CHECK(r->body == plugins);
  }
}

TEST_CASE("http api: with no room to store, a submission answers 507 and the server goes on", "[http_api]") {
  Fixture f;
  f.service.limit_storage(1);  // the pages there are: a few jobs fit in their free room, then none
  int status = 0;
  for (int i = 0; i < 200 && status != 507; ++i) status = f.client->Post("/jobs", kJob, "application/json")->status;
  REQUIRE(status == 507);
  const auto r = f.client->Post("/jobs", kJob, "application/json");
  CHECK(r->status == 507);
  CHECK(f.body(r)["error"] == "the server has no room to store this now (disk full); try again later");
  CHECK(f.client->Get("/health")->status == 200);
  f.service.limit_storage(0);
  CHECK(f.client->Post("/jobs", kJob, "application/json")->status == 201);
}
