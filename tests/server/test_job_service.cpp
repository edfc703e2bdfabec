#include <catch2/catch.hpp>

#include <filesystem>
#include <condition_variable>
#include <mutex>

#include "core/home.h"
#include "core/json_intake.h"
#include "core/weight_set_io.h"
#include "server/jobs/job_service.h"
#include "server/jobs/storage_full.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

const nlohmann::json kJob = nlohmann::json::parse(R"({"behaviour": "base", "iterations": 8, "rollouts": 4, "seed": 7})");

JobServiceOptions options(const std::string& dir, int max_running = 2) {
  JobServiceOptions o;
  o.data_dir = dir;
  o.max_running = max_running;
  return o;
}

bool reaches(JobService& s, const std::string& id, JobStatus status) {
  return test::eventually([&] { return s.get(id)->status == status; });
}

/// The weights an uninterrupted run of kJob ends with.
TrainingRun reference_run() {
  TrainingRun run("ref", parse_job(kJob, "test", *test::plugins(), {}));
  while (!run.finished()) {
    std::vector<RolloutOutcome> out;
    for (const RolloutTask& t : run.tasks()) out.push_back(test::fake_outcome(t));
    run.complete(out);
  }
  return run;
}

}  // namespace

TEST_CASE("job service: a submitted job trains to done with its weight files", "[job_service]") {
  test::TempDir dir("service");
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  const std::string id = service.submit(kJob);
  REQUIRE(reaches(service, id, JobStatus::done));
  CHECK(service.get(id)->iteration == 8);
  CHECK(service.curve(id).size() == 8);
  const auto file = service.weights_file(id, "latest");
  REQUIRE(file);
  CHECK(read_weight_set(*file).weights == reference_run().latest().weights);
  CHECK_FALSE(service.weights_file("nope", "latest").has_value());
}

TEST_CASE("job service: an invalid job is refused with every problem and stores nothing", "[job_service]") {
  test::TempDir dir("service");
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  try {
    service.submit(nlohmann::json::parse(R"({"behaviour": "base", "iterations": -1, "rollouts": "many",
                                              "initial": "/etc/passwd"})"));
    FAIL("accepted an invalid job");
  } catch (const JobError& e) {
    CHECK(e.problems().size() == 3);
  }
  CHECK_THROWS_AS(service.submit(nlohmann::json::array()), JobError);
  CHECK(service.list().empty());
}

TEST_CASE("job service: a job file is checked in one pass - an unknown scene is named beside the other problems",
          "[job_service]") {
  test::TempDir dir("service");
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  const nlohmann::json bad = nlohmann::json::parse(
      R"({"behaviour": "base", "iterations": -1, "scene": "no_such_scene", "scene_params": {"x": 1}})");
  const JobCheck checked = service.check(bad);
  CHECK_FALSE(checked.job);
  REQUIRE(checked.problems.size() == 2);
  CHECK_THAT(checked.problems[0], Catch::StartsWith("field 'iterations'"));
  CHECK_THAT(checked.problems[1], Catch::StartsWith("field 'scene'") && Catch::Contains("no_such_scene"));
  CHECK(checked.unchecked == std::vector<std::string>{"scene_params"});  // checked against the scene once the rest is right
  try {
    service.submit(bad);
    FAIL("accepted an invalid job");
  } catch (const JobError& e) {
    CHECK(e.problems() == checked.problems);  // submit says the same
  }
  // A known scene with the other fields wrong is no problem; the right file has none at all.
  nlohmann::json known = bad;
  known["scene"] = "obstacle";
  known.erase("scene_params");
  CHECK(service.check(known).problems.size() == 1);
  CHECK(service.check(known).unchecked.empty());
  known["iterations"] = 2;
  const JobCheck good = service.check(known);
  CHECK(good.problems.empty());
  REQUIRE(good.job);
  CHECK(good.job->scene == "obstacle");
  CHECK(service.list().empty());  // checking stores nothing
}

TEST_CASE("job service: a job that cannot run is refused at submission, and answers show no server paths", "[job_service]") {
  namespace fs = std::filesystem;
  test::TempDir dir("service");
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  const std::string id = service.submit(kJob);
  REQUIRE(reaches(service, id, JobStatus::done));
  const std::string home = locomod_home();
  // Relative to the tree, whether the build folder is inside it or not.
  const std::string data = fs::relative(fs::absolute(dir.path()), home).string();
  const auto problems = [&](const nlohmann::json& job) {
    try {
      service.submit(job);
    } catch (const JobError& e) {
      std::string all;
      for (const std::string& p : e.problems()) all += p + "\n";
      return all;
    }
    FAIL("accepted " << job.dump());
    return std::string();
  };
  const std::string absent = problems({{"behaviour", "base"}, {"initial", "weights/morf/no_such.json"}});
  CHECK_THAT(absent, Catch::Contains("'initial'") && Catch::Contains("no file"));
  // The database and another job's weights: answered exactly as a file that does not exist in
  // the same folder.
  for (const std::string& file : {data + "/locomod.db", data + "/weights/" + id + "/latest.json", std::string("CMakeLists.txt")}) {
    // A twin of the same length: a long path is shortened in messages, and must be alike.
    const std::string name = fs::path(file).filename().string();
    const std::string twin = (fs::path(file).parent_path() / (std::string(name.size() - 5, 'x') + ".json")).string();
    std::string p = problems({{"behaviour", "base"}, {"initial", file}});
    INFO("problems: " << p);
    // The message shows the path as printable() does, cut where it is long (the test folder's
    // name grows with the number of folders this process made before).
    const std::string shown = printable(file);
    REQUIRE(p.find(shown) != std::string::npos);
    CHECK(p.replace(p.find(shown), shown.size(), printable(twin)) == problems({{"behaviour", "base"}, {"initial", twin}}));
  }
  const std::string posture = "weights/morf/posture.json";
  CHECK_THAT(problems({{"behaviour", "obstacle"}, {"modules", {posture, posture}}}), Catch::Contains("a second 'posture'"));
  CHECK_THAT(problems({{"behaviour", "base"}, {"params", {{"w_slip", 1e308}}}}), Catch::Contains("params.w_slip"));
  const std::string scene = problems({{"behaviour", "base"}, {"scene", "no_such_scene"}});
  CHECK_THAT(scene, Catch::Contains("no_such_scene"));
  CHECK(scene.find(home) == std::string::npos);
  CHECK(service.list().size() == 1);  // nothing of the refused ones stored
}

TEST_CASE("job service: a restarted service resumes and ends bit-identical", "[job_service]") {
  test::TempDir dir("service");
  std::string id;
  {
    // Slow rollouts so that the service is torn down in the middle of the job.
    JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>(5ms));
    id = service.submit(kJob);
    REQUIRE(test::eventually([&] { return service.get(id)->iteration >= 3; }));
  }
  JobStore(dir.path() + "/locomod.db").get(id);  // the database is consistent after the teardown
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  REQUIRE(reaches(service, id, JobStatus::done));
  const TrainingRun ref = reference_run();
  CHECK(read_weight_set(*service.weights_file(id, "latest")).weights == ref.latest().weights);
  CHECK(read_weight_set(*service.weights_file(id, "best_mean")).weights == ref.best_mean().weights);
  CHECK(read_weight_set(*service.weights_file(id, "best_max")).weights == ref.best_max().weights);
  const nlohmann::json curve = service.curve(id);
  REQUIRE(curve.size() == 8);
  for (int i = 0; i < 8; ++i) CHECK(curve[i]["iteration"] == i);
}

TEST_CASE("job service: cancel abandons a running job's iteration, delete removes it", "[job_service]") {
  test::TempDir dir("service");
  // 4 rollouts of 400 ms: a cancel that waited for the iteration would see it counted.
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>(400ms));
  const std::string id = service.submit(kJob);
  REQUIRE(reaches(service, id, JobStatus::running));
  CHECK(service.cancel(id));
  CHECK(service.get(id)->status == JobStatus::cancelled);
  CHECK(service.get(id)->iteration == 0);  // the abandoned iteration was not counted
  CHECK(service.remove(id));
  CHECK_FALSE(service.get(id).has_value());
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/weights/" + id));
  CHECK_FALSE(service.cancel(id));
}

TEST_CASE("job service: running jobs share the executor - extra jobs wait queued", "[job_service]") {
  test::TempDir dir("service");
  auto executor = std::make_shared<test::FakeExecutor>(2ms);
  JobService service(options(dir.path(), 2), test::plugins(), executor);
  const std::string a = service.submit(kJob), b = service.submit(kJob), c = service.submit(kJob);
  CHECK(test::eventually([&] { return service.get(a)->iteration > 0 && service.get(b)->iteration > 0; }));
  CHECK(service.get(c)->status == JobStatus::queued);
  CHECK(service.cancel(c));
  REQUIRE(reaches(service, a, JobStatus::done));
  REQUIRE(reaches(service, b, JobStatus::done));
  // Both ran interleaved: b's first task came before a's last.
  const std::vector<std::string> ran = executor->ran();
  const auto first_b = std::find(ran.begin(), ran.end(), b);
  const auto last_a = std::find(ran.rbegin(), ran.rend(), a).base();
  CHECK(first_b < last_a);
  CHECK(service.get(c)->status == JobStatus::cancelled);
}

TEST_CASE("job service: ids are job- and 16 lowercase hex digits, and name no other kind", "[job_service]") {
  test::TempDir dir("service");
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  for (int i = 0; i < 20; ++i) {
    const std::string id = service.submit(kJob);
    CHECK(id.rfind("job-", 0) == 0);
    CHECK(is_id(IdKind::job, id));
    CHECK_FALSE(is_id(IdKind::eval, id));
  }
  const std::vector<std::string> bad = {"", "0123456789abcde", "0123456789abcdef0", "0123456789ABCDEF",
                                       "0123456789abcdeg", "../../etc/passwd", "0123456789abcde\xff",
                                       std::string("0123456789abcde\0", 16)};
  for (const std::string& b : bad) CHECK_FALSE(is_id(IdKind::job, "job-" + b));
}

TEST_CASE("job service: its events tell every change - submitted, running, each iteration, done, removed", "[job_service]") {
  test::TempDir dir("service");
  std::mutex mutex;
  std::vector<std::string> states;
  std::vector<nlohmann::json> points;
  std::vector<std::string> removed;
  JobEvents events;
  events.changed = [&](const JobSummary& j) {
    std::lock_guard<std::mutex> lock(mutex);
    states.push_back(std::string(to_string(j.status)) + " " + std::to_string(j.iteration));
  };
  events.iteration = [&](const std::string&, const nlohmann::json& point) {
    std::lock_guard<std::mutex> lock(mutex);
    points.push_back(point);
  };
  events.removed = [&](const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex);
    removed.push_back(id);
  };
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>(), events);
  const std::string id = service.submit(kJob);
  REQUIRE(reaches(service, id, JobStatus::done));
  REQUIRE(test::eventually([&] {  // the event follows the state that get() sees
    std::lock_guard<std::mutex> lock(mutex);
    return !states.empty() && states.back() == "done 8";
  }));
  const nlohmann::json curve = service.curve(id);
  REQUIRE(service.remove(id));
  std::lock_guard<std::mutex> lock(mutex);
  std::vector<std::string> expected = {"queued 0", "running 0"};
  for (int i = 1; i <= 8; ++i) expected.push_back("running " + std::to_string(i));
  expected.push_back("done 8");
  CHECK(states == expected);
  CHECK(nlohmann::json(points) == curve);
  REQUIRE(points.size() == 8);
  CHECK(removed == std::vector<std::string>{id});
}

TEST_CASE("job service: a job's log says it was submitted, started, each iteration and how it ended, as events too",
          "[job_service]") {
  test::TempDir dir("service");
  std::mutex mutex;
  std::vector<std::string> told;
  JobEvents events;
  events.logged = [&](const std::string& id, const JobLogLine& line) {
    std::lock_guard<std::mutex> lock(mutex);
    told.push_back(id + " " + line.text);
  };
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>(), events);
  const std::string id = service.submit(kJob);
  REQUIRE(reaches(service, id, JobStatus::done));
  REQUIRE(test::eventually([&] { return service.log(id).size() == 11; }));  // submitted, training, 8 iterations, done
  const std::vector<JobLogLine> log = service.log(id);
  CHECK(log[0].text.rfind("submitted: base on morf, 8 iterations of ", 0) == 0);
  CHECK(log[1].text == "training");
  CHECK(log[2].text.rfind("iteration 1/8: reward mean ", 0) == 0);
  CHECK(log[9].text.rfind("iteration 8/8: ", 0) == 0);
  CHECK(log[10].text == "done after 8 iterations");
  for (const JobLogLine& line : log) {
    CHECK(line.level == "info");
    CHECK(line.time > 0);
  }
  std::lock_guard<std::mutex> lock(mutex);
  REQUIRE(told.size() == log.size());
  CHECK(told.back() == id + " done after 8 iterations");
  CHECK(service.log("job-0123456789abcdef").empty());
}

TEST_CASE("job service: a job's definition is its resolved job and the file as submitted", "[job_service]") {
  test::TempDir dir("service");
  JobService service(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  const std::string id = service.submit(kJob);
  const auto d = service.definition(id);
  REQUIRE(d);
  CHECK((*d)["submitted"] == kJob);
  CHECK((*d)["job"]["iterations"] == 8);
  CHECK((*d)["job"]["robot"] == "morf");
  CHECK_FALSE(service.definition("0123456789abcdef").has_value());
}

namespace {

/// Fake rollouts that wait for open(): lets a test change the disk while a job is running.
class GatedExecutor : public test::FakeExecutor {
 public:
  std::vector<RolloutOutcome> run(const std::string& id, const RolloutJob& job, const std::vector<RolloutTask>& tasks,
                                  const std::atomic<bool>* abandon) override {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!open_ && !(abandon && abandon->load())) opened_.wait_for(lock, 10ms);
    lock.unlock();
    return FakeExecutor::run(id, job, tasks, abandon);
  }
  void open() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    opened_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable opened_;
  bool open_ = false;
};

/// 64 rollout rows per iteration: more than the free room in the pages there are.
const nlohmann::json kWideJob =
    nlohmann::json::parse(R"({"behaviour": "base", "iterations": 4, "rollouts": 64, "seed": 7})");

}  // namespace

TEST_CASE("job service: a full disk pauses a job with the reason shown, and it ends done once there is room",
          "[job_service]") {
  test::TempDir dir("service");
  JobServiceOptions o = options(dir.path());
  o.storage_retry_s = 0.05;
  std::vector<JobSummary> seen;
  std::mutex seen_mutex;
  JobEvents events;
  events.changed = [&](const JobSummary& j) {
    std::lock_guard<std::mutex> lock(seen_mutex);
    seen.push_back(j);
  };
  auto executor = std::make_shared<GatedExecutor>();
  JobService service(o, test::plugins(), executor, events);
  const std::string id = service.submit(kWideJob);
  REQUIRE(reaches(service, id, JobStatus::running));
  service.limit_storage(1);
  executor->open();
  REQUIRE(reaches(service, id, JobStatus::paused));
  const JobSummary paused = *service.get(id);
  CHECK_THAT(paused.error, Catch::StartsWith("paused: no room to store its progress ("));
  CHECK_THAT(paused.error, Catch::Contains("tries again every 0.05 s"));
  CHECK_THAT(paused.error, !Catch::Contains(std::filesystem::absolute(dir.path()).string()));
  CHECK_THAT(paused.error, !Catch::Contains(dir.path() + "/"));
  CHECK(service.list()[0].status == JobStatus::paused);
  // The event is delivered after the state is visible to get(): wait for it rather than race it.
  CHECK(test::eventually([&] {
    std::lock_guard<std::mutex> lock(seen_mutex);
    return std::any_of(seen.begin(), seen.end(), [](const JobSummary& j) { return j.status == JobStatus::paused; });
  }));
  service.limit_storage(0);  // room again: the next retry goes on from the last committed iteration
  REQUIRE(reaches(service, id, JobStatus::done));
  CHECK(service.get(id)->iteration == 4);
  CHECK(service.get(id)->error.empty());
  CHECK(service.curve(id).size() == 4);
}

TEST_CASE("job service: a paused job can be cancelled", "[job_service]") {
  test::TempDir dir("service");
  JobServiceOptions o = options(dir.path());
  o.storage_retry_s = 3600;  // no retry within the test
  auto executor = std::make_shared<GatedExecutor>();
  JobService service(o, test::plugins(), executor);
  const std::string id = service.submit(kWideJob);
  REQUIRE(reaches(service, id, JobStatus::running));
  service.limit_storage(1);
  executor->open();
  REQUIRE(reaches(service, id, JobStatus::paused));
  service.limit_storage(0);
  CHECK(service.cancel(id));
  CHECK(service.get(id)->status == JobStatus::cancelled);
}

TEST_CASE("job service: a submission that finds no room is StorageFull and stores nothing", "[job_service]") {
  test::TempDir dir("service");
  JobService service(options(dir.path()), test::plugins(), std::make_shared<GatedExecutor>());
  service.limit_storage(1);  // the pages there are: a few jobs fit in their free room, then none
  size_t stored = 0;
  bool full = false;
  for (int i = 0; i < 200 && !full; ++i) {
    try {
      service.submit(kJob);
      ++stored;
    } catch (const StorageFull&) {
      full = true;
    }
  }
  CHECK(full);
  CHECK(service.list().size() == stored);
}
