#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "server/jobs/job_store.h"
#include "server/jobs/storage_full.h"
#include "server/training/training_run.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

TrainingJob tiny_job(int iterations = 3) {
  // Parsed from text, as a job file is: positive integers are then unsigned, as parse_job wants.
  const std::string text = R"({"behaviour": "base", "rollouts": 3, "iterations": )" + std::to_string(iterations) + "}";
  return parse_job(nlohmann::json::parse(text), "test", *test::plugins(), {});
}

/// Runs one iteration of `run` on fake outcomes.
IterationRecord step(TrainingRun& run) {
  std::vector<RolloutOutcome> out;
  for (const RolloutTask& t : run.tasks()) out.push_back(test::fake_outcome(t));
  return run.complete(out);
}

/// Runs one iteration of `run` and commits it.
void commit_step(JobStore& store, TrainingRun& run, double seconds) {
  const IterationRecord r = step(run);
  store.commit_iteration(run_progress(run), r, seconds);
}

}  // namespace

TEST_CASE("job store: a job goes in queued and its summary comes back", "[job_store]") {
  test::TempDir dir("store");
  JobStore store(dir.path() + "/locomod.db");
  const TrainingJob job = tiny_job();
  store.create("a1", job, {{"behaviour", "base"}});
  const auto s = store.get("a1");
  REQUIRE(s);
  CHECK(s->status == JobStatus::queued);
  CHECK(s->behaviour == "base");
  CHECK(s->iteration == 0);
  CHECK(s->iterations == 3);
  CHECK(s->sigma == Approx(job.noise));
  CHECK_FALSE(s->mean_reward.has_value());
  CHECK_FALSE(store.get("nope").has_value());
  CHECK(store.load("a1").state.is_null());
  CHECK(training_job_from_json(store.load("a1").job, *test::plugins()).iterations == 3);
}

TEST_CASE("job store: each iteration commits rollouts, curve and the exact learner state", "[job_store]") {
  test::TempDir dir("store");
  JobStore store(dir.path() + "/locomod.db");
  store.create("j", tiny_job(), {});
  TrainingRun run("j", tiny_job());
  for (int i = 0; i < 2; ++i) commit_step(store, run, 0.5);

  const auto s = store.get("j");
  CHECK(s->iteration == 2);
  CHECK(s->sigma == run.sigma());
  CHECK(s->best_mean_reward == run.best_mean().provenance.reward);
  CHECK(s->seconds_per_iteration == Approx(0.5));
  CHECK(store.load("j").state == run.state());

  const nlohmann::json curve = store.curve("j");
  REQUIRE(curve.size() == 2);
  CHECK(curve[1]["iteration"] == 1);
  CHECK(curve[0]["terms"].contains("cost"));
  CHECK(store.rollouts("j", 1).size() == 3);
  CHECK(store.rollouts("j", 1)[2]["k"] == 2);
}

TEST_CASE("job store: an iteration committed twice is refused and changes nothing", "[job_store]") {
  test::TempDir dir("store");
  JobStore store(dir.path() + "/locomod.db");
  store.create("j", tiny_job(), {});
  TrainingRun run("j", tiny_job());
  const IterationRecord first = step(run);
  store.commit_iteration(run_progress(run), first, 0.1);
  const nlohmann::json state = store.load("j").state;
  CHECK_THROWS(store.commit_iteration(run_progress(run), first, 0.1));
  CHECK(store.curve("j").size() == 1);
  CHECK(store.rollouts("j", 0).size() == 3);
  CHECK(store.load("j").state == state);
  // A commit for a job that is gone fails too, leaving no orphan rows.
  TrainingRun other("ghost", tiny_job());
  CHECK_THROWS_WITH(commit_step(store, other, 0.1), Catch::Contains("ghost"));
  CHECK(store.rollouts("ghost", 0).empty());
}

TEST_CASE("job store: unfinished jobs in submission order - remove cascades", "[job_store]") {
  test::TempDir dir("store");
  const std::string path = dir.path() + "/locomod.db";
  {
    JobStore store(path);
    for (const char* id : {"c", "a", "b", "d"}) store.create(id, tiny_job(), {});
    store.set_status("a", JobStatus::done);
    store.set_status("b", JobStatus::running);
    store.set_status("d", JobStatus::failed, "it broke");
    TrainingRun run("c", tiny_job());
    commit_step(store, run, 0.1);
  }
  JobStore store(path);  // reopened: everything was on disk
  CHECK(store.unfinished() == std::vector<std::string>{"c", "b"});
  CHECK(store.get("d")->error == "it broke");
  CHECK(store.list().size() == 4);
  CHECK(store.list()[0].id == "c");
  CHECK(store.remove("c"));
  CHECK_FALSE(store.remove("c"));
  CHECK(store.curve("c").empty());
  CHECK(store.rollouts("c", 0).empty());
}

TEST_CASE("job store: status names round-trip and unknown ones are refused", "[job_store]") {
  for (JobStatus s : {JobStatus::queued, JobStatus::running, JobStatus::done, JobStatus::failed, JobStatus::cancelled,
                     JobStatus::paused})
    CHECK(job_status_from_string(to_string(s)) == s);
  CHECK_THROWS_WITH(job_status_from_string("sleeping"), Catch::Contains("sleeping"));
  CHECK(is_final(JobStatus::cancelled));
  CHECK_FALSE(is_final(JobStatus::running));
  CHECK_FALSE(is_final(JobStatus::paused));
}

TEST_CASE("job store: the summary names the robot, load gives the submitted file, curves start where asked", "[job_store]") {
  test::TempDir dir("store");
  JobStore store(dir.path() + "/locomod.db");
  const nlohmann::json submitted = {{"behaviour", "base"}, {"rollouts", 3}, {"iterations", 3}, {"name", "as sent"}};
  store.create("r", tiny_job(), submitted);
  CHECK(store.get("r")->robot == tiny_job().robot);
  CHECK(store.list().at(0).robot == tiny_job().robot);
  CHECK(store.load("r").submitted == submitted);
  TrainingRun run("r", tiny_job());
  for (int i = 0; i < 3; ++i) commit_step(store, run, 0.1);
  const nlohmann::json tail = store.curve("r", 1);
  REQUIRE(tail.size() == 2);
  CHECK(tail[0] == store.curve("r")[1]);
  CHECK(store.curve("r", 3).empty());
}

TEST_CASE("job store: an empty, foreign or damaged locomod.db is refused naming it - a missing one is made",
          "[job_store]") {
  test::TempDir dir("store");
  const std::string path = dir.path() + "/locomod.db";
  const auto refusal = [&] {
    try {
      JobStore store(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("opened");
  };
  CHECK(refusal() == "opened");  // fresh: made, with its tables
  {
    JobStore store(path);
    store.create("0123456789abcdef", tiny_job(), nlohmann::json::object());
  }
  CHECK(refusal() == "opened");
  CHECK(JobStore(path).list().size() == 1);

  std::ofstream(path, std::ios::trunc).close();  // zero bytes, as a full disk or a bad copy leaves it
  CHECK_THAT(refusal(), Catch::StartsWith(path) && Catch::Contains("empty file (0 bytes)"));
  CHECK(std::filesystem::file_size(path) == 0);  // left as it was

  std::ofstream(path, std::ios::trunc) << std::string(4096, 'x');  // not SQLite
  CHECK_THAT(refusal(), Catch::StartsWith(path) && Catch::Contains("not an intact SQLite database"));

  std::filesystem::remove(path);
  {
    SqliteDb other(path);  // another program's database
    other.exec("CREATE TABLE users (name TEXT); INSERT INTO users VALUES ('x')");
  }
  CHECK_THAT(refusal(), Catch::StartsWith(path) && Catch::Contains("another program's database") &&
                            Catch::Contains("users"));
  std::filesystem::remove(path);
  {
    SqliteDb other(path);
    other.exec("PRAGMA application_id = 42; CREATE TABLE jobs (id TEXT)");
  }
  CHECK_THAT(refusal(), Catch::Contains("application_id 42"));
}

TEST_CASE("job store: a database of an earlier version (no mark, our tables) is ours", "[job_store]") {
  test::TempDir dir("store");
  const std::string path = dir.path() + "/locomod.db";
  {
    JobStore store(path);
    store.create("0123456789abcdef", tiny_job(), nlohmann::json::object());
  }
  SqliteDb(path).exec("PRAGMA application_id = 0");
  CHECK(JobStore(path).list().size() == 1);
}

TEST_CASE("job store: past its size cap a commit is StorageFull and changes nothing", "[job_store]") {
  test::TempDir dir("store");
  JobStore store(dir.path() + "/locomod.db");
  // 64 rollout rows: more than the free room in the pages there are, so the commit needs new ones.
  const TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base", "rollouts": 64, "iterations": 3})"),
                                    "test", *test::plugins(), {});
  store.create("0123456789abcdef", job, nlohmann::json::object());
  TrainingRun run("0123456789abcdef", job);
  store.limit_size(1);
  const IterationRecord r = step(run);
  CHECK_THROWS_AS(store.commit_iteration(run_progress(run), r, 1.0), StorageFull);
  CHECK(store.get("0123456789abcdef")->iteration == 0);
  CHECK_THROWS_AS(store.create("0123456789abcdee", tiny_job(), nlohmann::json(std::string(100000, 'j'))), StorageFull);
  store.limit_size(0);
  store.commit_iteration(run_progress(run), r, 1.0);
  CHECK(store.get("0123456789abcdef")->iteration == 1);
}

TEST_CASE("job store: a query filters by state, behaviour, robot, tag and campaign, sorts and pages with the total",
          "[job_store]") {
  test::TempDir dir("store");
  JobStore store(dir.path() + "/locomod.db");
  for (int i = 0; i < 6; ++i)
    store.create("j" + std::to_string(i), tiny_job(), {}, i < 2 ? JobOrigin{"campaign-1", "step" + std::to_string(i)} : JobOrigin{});
  store.set_status("j1", JobStatus::done);
  store.set_status("j4", JobStatus::done);
  REQUIRE(store.annotate("j4", {std::string("a long run"), std::vector<std::string>{"sweep", "best"}}));
  REQUIRE(store.annotate("j5", {std::nullopt, std::vector<std::string>{"sweep"}}));
  const auto ids = [&](std::multimap<std::string, std::string> params) {
    std::vector<std::string> out;
    for (const JobSummary& j : store.query(parse_list_query(params, job_list_schema())).rows) out.push_back(j.id);
    return out;
  };
  using V = std::vector<std::string>;
  CHECK(ids({{"state", "done"}}) == V{"j1", "j4"});
  CHECK(ids({{"tag", "sweep"}}) == V{"j4", "j5"});
  CHECK(ids({{"tag", "best"}, {"state", "done"}}) == V{"j4"});
  CHECK(ids({{"campaign", "campaign-1"}}) == V{"j0", "j1"});
  CHECK(ids({{"behaviour", "base"}, {"robot", tiny_job().robot}}).size() == 6);
  CHECK(ids({{"robot", "quad"}}).empty());
  CHECK(ids({{"q", "LONG"}}) == V{"j4"});
  CHECK(ids({{"q", "step1"}}) == V{"j1"});
  CHECK(ids({{"sort", "-id"}, {"limit", "2"}}) == V{"j5", "j4"});
  const auto page = store.query(parse_list_query({{"state", "queued"}, {"limit", "1"}, {"offset", "1"}}, job_list_schema()));
  CHECK(page.total == 4);
  REQUIRE(page.rows.size() == 1);
  CHECK(page.rows[0].id == "j2");
  const auto j4 = store.get("j4");
  CHECK(j4->notes == "a long run");
  CHECK(j4->tags == V{"best", "sweep"});
  CHECK(store.get("j1")->campaign == "campaign-1");
  CHECK(store.get("j1")->step == "step1");
  // Tags replaced, notes kept; no such job: false and nothing made.
  REQUIRE(store.annotate("j4", {std::nullopt, V{}}));
  CHECK(store.get("j4")->tags.empty());
  CHECK(store.get("j4")->notes == "a long run");
  CHECK_FALSE(store.annotate("nope", {std::string("x"), V{"t"}}));
  store.remove("j5");
  CHECK(ids({{"tag", "sweep"}}).empty());
}

TEST_CASE("job store: a database from before notes, tags and campaigns gets their columns and keeps its jobs",
          "[job_store]") {
  test::TempDir dir("store");
  const std::string path = dir.path() + "/locomod.db";
  {
    JobStore store(path);
    store.create("0123456789abcdef", tiny_job(), nlohmann::json::object());
  }
  {
    SqliteDb db(path);
    db.exec("DROP TABLE job_tags; DROP INDEX jobs_campaign; DROP INDEX jobs_text; ALTER TABLE jobs DROP COLUMN notes; "
            "ALTER TABLE jobs DROP COLUMN campaign; ALTER TABLE jobs DROP COLUMN step");
  }
  JobStore store(path);
  REQUIRE(store.annotate("0123456789abcdef", {std::string("kept"), std::vector<std::string>{"old"}}));
  const auto j = store.get("0123456789abcdef");
  CHECK(j->notes == "kept");
  CHECK(j->tags == std::vector<std::string>{"old"});
  CHECK(j->campaign.empty());
}

TEST_CASE("job store: a job's log keeps its last lines in order, none for a job that is gone, and goes with the job",
          "[job_store]") {
  test::TempDir dir("store");
  const std::string path = dir.path() + "/locomod.db";
  {
    JobStore store(path);
    store.create("a", tiny_job(), {});
    store.create("b", tiny_job(), {});
    for (int i = 0; i < kJobLogLines + 3; ++i) store.log("a", {double(i), "info", "line " + std::to_string(i)});
    store.log("b", {1.5, "error", "failed: it broke"});
    store.log("gone", {2, "info", "no job"});
  }
  JobStore store(path);  // reopened: the lines were on disk
  const std::vector<JobLogLine> a = store.log_lines("a");
  REQUIRE(a.size() == size_t(kJobLogLines));
  CHECK(a.front().text == "line 3");
  CHECK(a.back().text == "line " + std::to_string(kJobLogLines + 2));
  CHECK(a.back().time == double(kJobLogLines + 2));
  REQUIRE(store.log_lines("b").size() == 1);
  CHECK(store.log_lines("b")[0].level == "error");
  CHECK(store.log_lines("gone").empty());
  REQUIRE(store.remove("a"));
  CHECK(store.log_lines("a").empty());
  store.create("a", tiny_job(), {});  // the same id again starts a log of its own
  CHECK(store.log_lines("a").empty());
}
