// Bounded, seeded fuzzing of everything locomod reads from outside: thousands of mutated job
// files, evaluation plans, scenes, robot files, weight sets, controller files and recordings
// through their parsers, and mutated HTTP requests at a job server on loopback. Each case must
// end in success or a clear error (an exception naming the file; a 4xx answer), never a crash,
// a hang or a 5xx. LOCOMOD_FUZZ_SEED and LOCOMOD_FUZZ_SCALE explore beyond the suite's cases.
#include <catch2/catch.hpp>


#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <thread>

#include "../server/raw_http_support.h"
#include "../server/recording_test_support.h"
#include "../server/server_test_support.h"
#include "core/home.h"
#include "core/json_intake.h"
#include "core/weight_set_io.h"
#include "json_mutator.h"
#include "server/evaluation/evaluation_plan.h"
#include "server/evaluation/evaluation_replay.h"
#include "sim/controller_assembly.h"
#include "server/execution/training_job.h"
#include "server/jobs/event_hub.h"
#include "server/campaigns/campaign.h"
#include "server/jobs/campaign_service.h"
#include "server/jobs/eval_service.h"
#include "server/jobs/http_api.h"
#include "sim/robot_config.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"
// Last: httplib brings glibc's <resolv.h>, whose macros break the Eigen headers above.
#include "../server/api_test_support.h"
#include "server/jobs/http_support.h"

using namespace locomod;
namespace fs = std::filesystem;

namespace {

uint64_t env_number(const char* name, uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

const uint64_t kSeed = env_number("LOCOMOD_FUZZ_SEED", 20261216);
const uint64_t kScale = env_number("LOCOMOD_FUZZ_SCALE", 1);

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The committed files of one kind: the seeds every mutant starts from.
std::vector<std::string> corpus(const std::string& folder, const std::string& must_contain = "") {
  std::vector<std::string> texts;
  for (const auto& e : fs::directory_iterator(fs::path(LOCOMOD_TEST_SOURCE_DIR) / folder))
    if (e.path().extension() == ".json") {
      std::string t = read_text(e.path());
      if (t.find(must_contain) != std::string::npos) texts.push_back(std::move(t));
    }
  REQUIRE_FALSE(texts.empty());
  return texts;
}

struct Tally {
  int cases = 0, accepted = 0, refused = 0;
};

/// Feeds `cases` mutants of the corpus, each written to `file`, to `parse`; a refusal must be
/// a std::exception whose message names the file, and no case may take more than 2 s.
Tally fuzz_parser(const std::string& kind, const std::vector<std::string>& seeds, const fs::path& file, int cases,
                  const std::function<void(const std::string&)>& parse) {
  fuzz::JsonMutator mutator(kSeed ^ std::hash<std::string>{}(kind));
  Tally t;
  for (int i = 0; i < cases; ++i) {
    const std::string text = mutator.mutate(seeds[mutator.pick(seeds.size())]);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    const auto start = std::chrono::steady_clock::now();
    ++t.cases;
    try {
      parse(file.string());
      ++t.accepted;
    } catch (const std::exception& e) {
      ++t.refused;
      const std::string msg = e.what();
      if (msg.find(file.filename().string()) == std::string::npos) {
        INFO(kind << " case " << i << " (seed " << kSeed << "): " << printable(text, 400));
        FAIL_CHECK("an error that does not name the file: " << printable(msg, 400));
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (s > 2.0) FAIL_CHECK(kind << " case " << i << " took " << s << " s");
  }
  std::printf("fuzz %s: %d cases (seed %llu): %d accepted, %d refused\n", kind.c_str(), t.cases,
              static_cast<unsigned long long>(kSeed), t.accepted, t.refused);
  return t;
}

/// A mutant of a URDF: one to three attribute values replaced by a hostile number or by another
/// attribute's value (which makes loops, self-parents and dangling links out of link names).
std::string mutate_urdf(fuzz::JsonMutator& m, std::string text) {
  static const std::vector<std::string> numbers = {"1e300", "-1e300", "nan", "inf", "0", "-0", "1e-300", "5e-324",
                                                   "1e6 1e6 1e6", "", "1 2", "0 0 0"};
  std::vector<std::pair<size_t, size_t>> values;  // [start, end) of every "..." in the text
  for (size_t at = text.find('"'); at != std::string::npos; at = text.find('"', at + 1)) {
    const size_t end = text.find('"', at + 1);
    if (end == std::string::npos) break;
    values.push_back({at + 1, end});
    at = end;
  }
  const int changes = 1 + int(m.pick(3));
  for (int i = 0; i < changes && !values.empty(); ++i) {
    const auto [from, to] = values[m.pick(values.size())];
    const auto [other_from, other_to] = values[m.pick(values.size())];
    const std::string by = m.pick(2) ? numbers[m.pick(numbers.size())] : text.substr(other_from, other_to - other_from);
    text.replace(from, to - from, by);
    return i + 1 < changes ? mutate_urdf(m, text) : text;  // positions moved: find them again
  }
  return text;
}

}  // namespace

TEST_CASE("fuzz: mutated URDFs end in a robot model or an error naming the file", "[fuzz]") {
  // A fixed joint closing a loop below the root crashed `robot check` with a stack overflow.
  const test::TempDir dir("fuzz_urdf");
  const fs::path src = LOCOMOD_TEST_SOURCE_DIR;
  fuzz::JsonMutator m(kSeed ^ 0x75726466);
  int cases = 0, refused = 0;
  for (const std::string robot : {"morf", "quad", "hexa"}) {
    const std::string urdf = read_text(src / "robots" / (robot + ".urdf"));
    std::string json = read_text(src / "robots" / (robot + ".json"));
    const std::string name = "\"" + robot + ".urdf\"";
    json.replace(json.find(name), name.size(), "\"mutant.urdf\"");
    std::ofstream(fs::path(dir.path()) / "mutant.json") << json;
    for (int i = 0; i < int(300 * kScale); ++i, ++cases) {
      const std::string text = mutate_urdf(m, urdf);
      std::ofstream(fs::path(dir.path()) / "mutant.urdf", std::ios::binary | std::ios::trunc) << text;
      try {
        sim::load_robot_model((fs::path(dir.path()) / "mutant.json").string());
      } catch (const std::exception& e) {
        ++refused;
        if (std::string(e.what()).find("mutant.") == std::string::npos) {
          INFO(robot << " case " << i << " (seed " << kSeed << "): " << printable(text, 2000));
          FAIL_CHECK("an error that names no file: " << printable(e.what(), 400));
        }
      }
    }
  }
  std::printf("fuzz urdf: %d cases (seed %llu): %d refused\n", cases, static_cast<unsigned long long>(kSeed), refused);
  CHECK(refused > 0);
}

TEST_CASE("fuzz: mutated input files end in success or an error naming the file", "[fuzz]") {
  const test::TempDir dir("fuzz");
  const PluginRegistry& plugins = *test::plugins();
  const int n = int(1500 * kScale);
  const fs::path d = dir.path();
  // What the mutants name beside themselves: the robot's URDF, the controller files' weight sets.
  const fs::path src = LOCOMOD_TEST_SOURCE_DIR;
  for (const std::string robot : {"morf", "quad", "hexa"})
    fs::copy_file(src / "robots" / (robot + ".urdf"), d / (robot + ".urdf"));
  for (const auto& e : fs::directory_iterator(src / "weights" / "morf")) fs::copy_file(e.path(), d / e.path().filename());
  int total = 0;
  const auto run = [&](const std::string& kind, const std::vector<std::string>& seeds, const std::string& name,
                       const std::function<void(const std::string&)>& parse) {
    const Tally t = fuzz_parser(kind, seeds, d / name, n, parse);
    CHECK(t.refused > 0);  // the mutants do reach the checks
    total += t.cases;
  };
  run("job", corpus("jobs/morf", "behaviour"), "job.json", [&](const std::string& p) { read_job_file(p, plugins); });
  run("plan", corpus("plans"), "plan.json", [](const std::string& p) { read_eval_plan(p); });
  run("scene", corpus("environments"), "scene.json", [](const std::string& p) { sim::load_scene(p, {}, sim::robot_model("morf").scene_variables()); });
  // The whole model, so that what the robot file says is checked against its URDF too.
  run("robot", corpus("robots"), "robot.json", [](const std::string& p) { sim::load_robot_model(p); });
  run("weights", corpus("weights/morf", "locomod.weights"), "weights.json",
      [](const std::string& p) { read_weight_set(p); });
  run("controller", corpus("weights/morf", "locomod.controller"), "controller.json",
      [&](const std::string& p) { make_controller(read_controller_spec(p), plugins, sim::robot_model("morf").layout); });
  run("recording", {test::short_recording(0.2).dump()}, "recording.json",
      [](const std::string& p) { read_recording(p); });
  std::printf("fuzz files: %d cases in all (seed %llu)\n", total, static_cast<unsigned long long>(kSeed));
}

namespace {

/// Sends `request` on a fresh loopback connection and returns the answer's status: 0 when the
/// server closed without one, -1 when it did not answer in 5 s. An incomplete request is
/// followed by closing the sending side, so that the server sees its end instead of waiting
/// (httplib answers nothing to a client that closed its side, so complete ones keep it open).
int raw_status(int port, const std::string& request, bool complete = true) {
  test::RawConnection c(port);
  c.send(request);
  if (!complete) c.finish_sending();
  const auto start = std::chrono::steady_clock::now();
  const test::RawAnswer a = c.read_answer(std::chrono::seconds(5));
  if (a.status == 0 && std::chrono::steady_clock::now() - start >= std::chrono::seconds(5)) return -1;
  return a.status;
}

std::string request_line(fuzz::JsonMutator& m) {
  static const std::vector<std::string> methods = {"GET", "POST", "DELETE", "PUT", "HEAD", "OPTIONS", "G\xffT", ""};
  static const std::vector<std::string> paths = {
      "/health", "/plugins", "/jobs", "/jobs/0123456789abcdef", "/jobs/%ff", "/jobs/%c0%af/curve",
      "/jobs/%ed%a0%80/weights/latest", "/jobs/x/weights/%80", "/jobs/%ff/cancel", "/jobs/" + std::string(5000, 'a'),
      "/jobs/../../etc/passwd", "/jobs/%00", "/%", "*", "/jobs?x=%ff", "/jobs/\xff\xfe"};
  return methods[m.pick(methods.size())] + " " + paths[m.pick(paths.size())] + " HTTP/1.1\r\n";
}

}  // namespace

TEST_CASE("fuzz: mutated HTTP requests get an answer below 500 and leave the server serving", "[fuzz]") {
  const test::TempDir dir("fuzz-http");
  JobServiceOptions options;
  options.data_dir = dir.path() + "/data";
  JobService service(options, test::plugins(), std::make_shared<test::FakeExecutor>());
  HttpApi api(service, "");
  const int port = api.bind("127.0.0.1", 0);
  std::thread server([&] { api.serve(); });
  REQUIRE(test::eventually([&] { return raw_status(port, "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n") == 200; }));

  fuzz::JsonMutator m(kSeed);
  const std::vector<std::string> jobs = corpus("jobs/morf", "behaviour");
  const int n = int(1500 * kScale);
  int answered = 0, closed = 0;
  for (int i = 0; i < n; ++i) {
    std::string body = m.pick(4) ? m.mutate(jobs[m.pick(jobs.size())]) : std::string(m.pick(3000), '[');
    std::string req = m.pick(5) ? request_line(m) : m.mutate("POST /jobs HTTP/1.1\r\n");
    req += "Host: 127.0.0.1\r\nConnection: close\r\n";
    bool complete = true;
    switch (m.pick(5)) {
      case 0: {
        const bool short_chunk = m.pick(4) == 0;  // a chunk longer than what follows
        complete = !short_chunk;
        char size[32];
        std::snprintf(size, sizeof size, "%zx\r\n", body.size() + (short_chunk ? 7 : 0));
        req += "Transfer-Encoding: chunked\r\n\r\n" + (size + body + "\r\n0\r\n\r\n");
        break;
      }
      case 1: {
        const size_t declared = body.size() * m.pick(3);
        complete = declared <= body.size();
        req += "Content-Length: " + std::to_string(declared) + "\r\n\r\n" + body;
        break;
      }
      case 2: req += "Content-Length: -1\r\n\r\n" + body; break;
      case 3: req += m.mutate("Content-Type: application/json\r\nContent-Length: 2\r\n\r\n{}"); complete = false; break;
      default: req += "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body; break;
    }
    if (m.pick(6) == 0) {  // cut anywhere
      req.resize(m.pick(req.size() + 1));
      complete = false;
    }
    const int status = raw_status(port, req, complete);
    if (status == -1 || status >= 500) {
      INFO("case " << i << " (seed " << kSeed << "): " << printable(req, 600));
      FAIL_CHECK((status == -1 ? std::string("no answer within 5 s") : "answered " + std::to_string(status)));
    }
    (status > 0 ? answered : closed)++;
  }
  std::printf("fuzz http: %d requests (seed %llu): %d answered, %d closed without an answer\n", n,
              static_cast<unsigned long long>(kSeed), answered, closed);
  CHECK(answered > n / 2);
  CHECK(raw_status(port, "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n") == 200);
  // Whatever was accepted is a job that parses and trains; nothing else was stored.
  for (const JobSummary& j : service.list()) CHECK_FALSE(j.behaviour.empty());
  api.stop();
  server.join();
}

namespace {

/// How one fuzzed connection ended.
enum class Outcome { answered, closed, failed };

/// Reads the answers on `c` until the server closes it; `failed` (with `why`) on a 5xx or when
/// the server neither answers nor closes within 5 s. An event stream's 200 ends the reading.
Outcome finish(test::RawConnection& c, std::string& why) {
  Outcome o = Outcome::closed;
  while (true) {
    const auto start = std::chrono::steady_clock::now();
    const test::RawAnswer a = c.read_answer(std::chrono::seconds(5));
    if (a.status == 0) {
      if (std::chrono::steady_clock::now() - start < std::chrono::seconds(5)) return o;
      why = "neither answered nor closed within 5 s";
      return Outcome::failed;
    }
    if (a.status >= 500) {
      why = "answered " + std::to_string(a.status);
      return Outcome::failed;
    }
    o = Outcome::answered;
    if (a.headers.find("text/event-stream") != std::string::npos) return o;
  }
}

/// Rollouts that wait until they are abandoned: plans the fuzzer gets accepted stay queued or
/// running, costing nothing, until the services stop.
class IdleExecutor : public Executor {
 public:
  std::vector<RolloutOutcome> run(const std::string&, const RolloutJob&, const std::vector<RolloutTask>&,
                                  const std::atomic<bool>* abandon) override {
    while (!(abandon && abandon->load())) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return {};
  }
  void forget(const std::string&) override {}
  int workers() const override { return 1; }
};

/// A plan of `cases` cases, each swept over `params` parameters of `values` values: the sizes
/// the arithmetic must refuse without building anything.
nlohmann::json swept_plan(size_t cases, size_t params, size_t values, size_t seeds) {
  nlohmann::json set = nlohmann::json::object();
  for (size_t p = 0; p < params; ++p)
    for (size_t v = 0; v < values; ++v) set["plate_height" + std::to_string(p)].push_back(0.01 + 1e-4 * v);
  nlohmann::json c = nlohmann::json::array();
  for (size_t i = 0; i < cases; ++i)
    c.push_back({{"name", "c" + std::to_string(i)}, {"scene", "obstacle"}, {"set", set},
                 {"seeds", {{"from", 0}, {"count", seeds}}}});
  return {{"format", "locomod.eval"}, {"version", 1}, {"controller", "weights/morf/base.json"}, {"cases", c}};
}

}  // namespace

TEST_CASE("fuzz: connection patterns (idle, half, slow, garbage, pipelined, streams) leave it serving", "[fuzz]") {
  const test::TempDir dir("fuzz-conn");
  JobServiceOptions options;
  options.data_dir = dir.path() + "/data";
  JobService service(options, test::plugins(), std::make_shared<test::FakeExecutor>());
  EventHub hub;
  ApiServices services{service};
  services.events = &hub;
  HttpOptions http;
  http.connections.header_timeout = std::chrono::seconds(1);  // so that the stalled ones end soon
  http.connections.keep_alive_timeout = std::chrono::seconds(1);
  HttpApi api(services, "", http);
  const int port = api.bind("127.0.0.1", 0);
  std::thread server([&] { api.serve(); });
  const std::string health = "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  REQUIRE(test::eventually([&] { return raw_status(port, health) == 200; }));

  fuzz::JsonMutator m(kSeed ^ 0x636f6e6eULL);
  const std::vector<std::string> jobs = corpus("jobs/morf", "behaviour");
  const auto request = [&] {
    const std::string body = jobs[m.pick(jobs.size())];
    return request_line(m) + "Host: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: " +
           std::to_string(body.size()) + "\r\n\r\n" + body;
  };
  const int batches = int(8 * kScale), per_batch = 15;
  int patterns = 0, connections = 0, answered = 0, closed = 0, failures = 0;
  std::map<std::string, int> kinds;
  for (int b = 0; b < batches; ++b) {
    std::vector<std::pair<std::string, std::unique_ptr<test::RawConnection>>> open;
    std::vector<test::RawConnection*> slow;
    const auto add = [&](const std::string& kind, const std::string& bytes) {
      open.emplace_back(kind, std::make_unique<test::RawConnection>(port));
      open.back().second->send(bytes);
      return open.back().second.get();
    };
    for (int p = 0; p < per_batch; ++p, ++patterns) {
      switch (m.pick(7)) {
        case 0:
          for (size_t k = 1 + m.pick(40); k > 0; --k) add("idle", "");
          ++kinds["idle"];
          break;
        case 1: {
          const std::string r = request();
          add("half", r.substr(0, m.pick(r.size())));
          ++kinds["half"];
          break;
        }
        case 2:
          slow.push_back(add("slow", "G"));
          ++kinds["slow"];
          break;
        case 3: {
          std::string junk(m.pick(3000), '\0');
          for (char& c : junk) c = char(m.pick(256));
          add("garbage", junk + (m.pick(2) ? "\r\n\r\n" : ""));
          ++kinds["garbage"];
          break;
        }
        case 4: {
          std::string many;
          for (size_t k = 2 + m.pick(4); k > 0; --k) many += m.pick(2) ? health : request();
          add("pipelined", many);
          ++kinds["pipelined"];
          break;
        }
        case 5:
          add("stream", "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
          ++kinds["stream"];
          break;
        default:
          add("mutated", m.mutate(request()));
          ++kinds["mutated"];
          break;
      }
    }
    for (const char* byte : {"E", "T", " "})  // the slow ones go on, a byte at a time
      for (test::RawConnection* c : slow) c->send(byte);
    // While they all wait, a fresh client is served.
    if (raw_status(port, health) != 200) {
      ++failures;
      FAIL_CHECK("batch " << b << " (seed " << kSeed << "): GET /health unanswered while the patterns wait");
    }
    for (auto& [kind, c] : open) {
      ++connections;
      std::string why;
      switch (finish(*c, why)) {
        case Outcome::answered: ++answered; break;
        case Outcome::closed: ++closed; break;
        case Outcome::failed:
          ++failures;
          FAIL_CHECK("batch " << b << " (seed " << kSeed << "), " << kind << " connection: " << why);
          break;
      }
    }
  }
  std::printf("fuzz connections: %d patterns in %d connections (seed %llu): %d answered, %d closed by the server, "
              "%d crashes, hangs or 5xx;",
              patterns, connections, static_cast<unsigned long long>(kSeed), answered, closed, failures);
  for (const auto& [kind, count] : kinds) std::printf(" %s %d", kind.c_str(), count);
  std::printf("\n");
  CHECK(failures == 0);
  CHECK(raw_status(port, health) == 200);
  api.stop();
  server.join();
}

TEST_CASE("fuzz: mutated, huge and deep plans and campaigns get an answer below 500", "[fuzz]") {
  const test::TempDir dir("fuzz-plans");
  JobServiceOptions options;
  options.data_dir = dir.path() + "/data";
  JobService jobs(options, test::plugins(), std::make_shared<IdleExecutor>());
  EvalServiceOptions eo;
  eo.data_dir = options.data_dir;
  EvalService evals(eo, jobs);
  CampaignService campaigns(jobs, options.data_dir, &evals);
  ApiServices services{jobs};
  services.evals = &evals;
  services.campaigns = &campaigns;
  HttpApi api(services, "");
  test::Serving serving(api);
  httplib::Client client("127.0.0.1", serving.port());
  client.set_read_timeout(5, 0);
  REQUIRE(test::eventually([&] { return bool(client.Get("/health")); }));

  fuzz::JsonMutator m(kSeed ^ 0x9a11);
  const std::vector<std::string> plans = corpus("plans");
  const std::string campaign_file = inline_campaign_file(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/jobs/morf/campaign.json").dump();
  const int n = int(1500 * kScale);
  int requests = 0, accepted = 0, refused = 0, failures = 0;
  const auto send = [&](const std::string& route, const std::string& body) {
    ++requests;
    const auto r = client.Post(route.c_str(), body, "application/json");
    if (!r || r->status >= 500) {
      ++failures;
      INFO(route << " (seed " << kSeed << "): " << printable(body, 600));
      FAIL_CHECK((r ? "answered " + std::to_string(r->status) : std::string("no answer within 5 s")));
      return;
    }
    (r->status < 300 ? accepted : refused)++;
  };
  for (int i = 0; i < n; ++i) {
    const std::string plan = m.mutate(plans[m.pick(plans.size())]);
    switch (m.pick(4)) {
      case 0: send("/campaigns", m.mutate(campaign_file)); break;
      case 1: {  // a mutated plan as a campaign's evaluation step
        nlohmann::json c = nlohmann::json::parse(campaign_file);
        const nlohmann::json p = nlohmann::json::parse(plan, nullptr, false);
        c["steps"].push_back({{"id", "eval"}, {"eval", p.is_discarded() ? nlohmann::json(plan) : p}});
        send("/campaigns", c.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
        break;
      }
      default: send("/evals", plan); break;
    }
  }
  // Huge: the largest sweeps and seed counts that fit the body limit, alone and as campaign steps.
  const std::vector<nlohmann::json> huge = {swept_plan(1, 4, 56, 1), swept_plan(1, 4, 20000, 100000),
                                            swept_plan(100, 1, 1, 100000), swept_plan(3000, 2, 3, 3)};
  for (const nlohmann::json& p : huge) {
    REQUIRE(p.dump().size() < http::kMaxBody);
    send("/evals", p.dump());
    nlohmann::json c = nlohmann::json::parse(campaign_file);
    c["steps"].push_back({{"id", "eval"}, {"eval", p}});
    if (c.dump().size() < http::kMaxBody) send("/campaigns", c.dump());
  }
  // Deep: nesting where a plan or a campaign takes an object or an array.
  for (const size_t depth : {10, 100, 1000, 100000}) {
    const std::string deep = std::string(depth, '[') + std::string(depth, ']');
    if (depth <= 1000) {  // within what this side's JSON can hold; the server refuses deeper text itself
      nlohmann::json p = swept_plan(1, 1, 2, 1);
      p["cases"][0]["set"]["plate_height0"] = nlohmann::json::parse(deep);
      send("/evals", p.dump());
    }
    send("/evals", R"({"format": "locomod.eval", "version": 1, "cases": )" + deep + "}");
    send("/campaigns", R"({"format": "locomod.campaign", "version": 1, "steps": [{"id": "e", "eval": )" + deep + "}]}");
  }
  std::printf("fuzz plans and campaigns: %d requests (seed %llu): %d accepted, %d refused, %d crashes, hangs or 5xx\n",
              requests, static_cast<unsigned long long>(kSeed), accepted, refused, failures);
  CHECK(requests >= n + int(huge.size()) + 11);  // each campaign with a huge step too, where it fits the limit
  CHECK(failures == 0);
  CHECK(refused > 0);
  CHECK(client.Get("/health")->status == 200);
}
