#include "server/jobs/job_store.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace locomod {

namespace {

const char* const kStatusNames[] = {"queued", "running", "done", "failed", "cancelled", "paused"};
constexpr int kStatusCount = 6;
/// PRAGMA application_id of locomod.db ("LCMD"): marks the file as ours for the next start.
constexpr int64_t kApplicationId = 0x4c434d44;

/// `path`, unless it is a file of zero bytes: SQLite would take that for a new database and the
/// server would start empty while the jobs' weight files are still on disk.
const std::string& not_empty(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0)
    throw std::runtime_error(path + ": an empty file (0 bytes), not a locomod database; if the jobs are to go, "
                             "delete it; else restore it from a backup");
  return path;
}

/// Refuses a file that is not SQLite, is damaged, or is another program's database: the server
/// would otherwise start on nothing, or fail at the first query. A file without the mark (made
/// before there was one) is ours when every table in it is one of ours; it gets the mark.
void check_own_database(SqliteDb& db, bool existed) {
  int64_t mark = 0;
  if (existed) {
    db.check_intact();
    SqliteStatement id(db, "PRAGMA application_id");
    id.step();
    mark = id.integer(0);
    SqliteStatement others(db,
                           "SELECT group_concat(name, ', ') FROM sqlite_master WHERE type = 'table' AND name NOT IN "
                           "('jobs', 'iterations', 'rollouts', 'job_tags', 'job_log', 'evals', 'eval_rollouts', 'campaigns')");
    others.step();
    if (id.integer(0) != kApplicationId && (id.integer(0) != 0 || !others.is_null(0)))
      throw std::runtime_error(db.path() + ": another program's database (application_id " +
                               std::to_string(id.integer(0)) + (others.is_null(0) ? "" : ", tables " + others.text(0)) +
                               "), not locomod's; give `serve --data` a folder of its own");
  }
  if (mark != kApplicationId) db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
}

const char* const kSchema = R"(
CREATE TABLE IF NOT EXISTS jobs (
  id TEXT PRIMARY KEY,
  seq INTEGER NOT NULL,
  name TEXT NOT NULL,
  behaviour TEXT NOT NULL,
  status TEXT NOT NULL,
  error TEXT NOT NULL DEFAULT '',
  submitted TEXT NOT NULL,
  job TEXT NOT NULL,
  iterations INTEGER NOT NULL,
  iteration INTEGER NOT NULL DEFAULT 0,
  sigma REAL,
  mean_reward REAL,
  best_mean_reward REAL,
  best_max_reward REAL,
  state TEXT,
  created REAL NOT NULL,
  updated REAL NOT NULL,
  notes TEXT NOT NULL DEFAULT '',
  campaign TEXT NOT NULL DEFAULT '',
  step TEXT NOT NULL DEFAULT '');
-- Reward columns may hold NULL: SQLite stores a NaN reward that way.
CREATE TABLE IF NOT EXISTS iterations (
  job TEXT NOT NULL REFERENCES jobs(id) ON DELETE CASCADE,
  iteration INTEGER NOT NULL,
  sigma REAL,
  mean REAL,
  max REAL,
  min REAL,
  failures INTEGER NOT NULL,
  terms TEXT NOT NULL,
  theta TEXT NOT NULL,
  seconds REAL NOT NULL,
  PRIMARY KEY (job, iteration));
CREATE TABLE IF NOT EXISTS rollouts (
  job TEXT NOT NULL,
  iteration INTEGER NOT NULL,
  k INTEGER NOT NULL,
  reward REAL,
  terms TEXT NOT NULL,
  failure TEXT NOT NULL,
  PRIMARY KEY (job, iteration, k),
  FOREIGN KEY (job, iteration) REFERENCES iterations(job, iteration) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS job_tags (
  job TEXT NOT NULL REFERENCES jobs(id) ON DELETE CASCADE,
  tag TEXT NOT NULL,
  PRIMARY KEY (job, tag));
-- What the server said about a job, its last kJobLogLines lines (n counts from 1).
CREATE TABLE IF NOT EXISTS job_log (
  job TEXT NOT NULL REFERENCES jobs(id) ON DELETE CASCADE,
  n INTEGER NOT NULL,
  time REAL NOT NULL,
  level TEXT NOT NULL,
  text TEXT NOT NULL,
  PRIMARY KEY (job, n));
)";

/// The columns a database made before notes, tags and campaigns lacks, added as it opens.
const char* const kLaterColumns[][2] = {{"notes", "TEXT NOT NULL DEFAULT ''"},
                                       {"campaign", "TEXT NOT NULL DEFAULT ''"},
                                       {"step", "TEXT NOT NULL DEFAULT ''"}};

/// What GET /jobs filters and sorts by, so that a page of 10,000 jobs is read, not scanned.
const char* const kIndexes = R"(
CREATE INDEX IF NOT EXISTS jobs_seq ON jobs(seq);
CREATE INDEX IF NOT EXISTS jobs_status ON jobs(status, created, seq);
CREATE INDEX IF NOT EXISTS jobs_behaviour ON jobs(behaviour, seq);
CREATE INDEX IF NOT EXISTS jobs_robot ON jobs(json_extract(job, '$.robot'), seq);
CREATE INDEX IF NOT EXISTS jobs_campaign ON jobs(campaign, seq);
CREATE INDEX IF NOT EXISTS jobs_created_seq ON jobs(created, seq);
CREATE INDEX IF NOT EXISTS jobs_updated ON jobs(updated, seq);
-- What q= reads, so that a search scans this index, not the rows with their learner states.
CREATE INDEX IF NOT EXISTS jobs_text ON jobs(name, id, behaviour, notes, campaign, step, seq);
CREATE INDEX IF NOT EXISTS job_tags_tag ON job_tags(tag, job);
)";

void add_later_columns(SqliteDb& db) {
  std::vector<std::string> have;
  SqliteStatement info(db, "PRAGMA table_info(jobs)");
  while (info.step()) have.push_back(info.text(1));
  for (const auto& [name, type] : kLaterColumns)
    if (std::find(have.begin(), have.end(), name) == have.end())
      db.exec(std::string("ALTER TABLE jobs ADD COLUMN ") + name + " " + type);
}

const char* const kSummaryColumns =
    "id, name, behaviour, status, error, iteration, iterations, sigma, mean_reward, best_mean_reward, "
    "best_max_reward, created, updated, "
    "(SELECT avg(seconds) FROM (SELECT seconds FROM iterations i WHERE i.job = jobs.id "
    "ORDER BY iteration DESC LIMIT 5)), "
    // The robot lives only in the resolved job: a column of its own would need a migration.
    "coalesce(json_extract(job, '$.robot'), ''), notes, campaign, step, "
    "(SELECT json_group_array(tag) FROM (SELECT tag FROM job_tags t WHERE t.job = jobs.id ORDER BY tag))";

JobSummary summary_from(const SqliteStatement& s) {
  JobSummary j;
  j.id = s.text(0);
  j.name = s.text(1);
  j.behaviour = s.text(2);
  j.status = job_status_from_string(s.text(3));
  j.error = s.text(4);
  j.iteration = static_cast<int>(s.integer(5));
  j.iterations = static_cast<int>(s.integer(6));
  j.sigma = s.real_or_null(7);
  j.mean_reward = s.real_or_null(8);
  j.best_mean_reward = s.real_or_null(9);
  j.best_max_reward = s.real_or_null(10);
  j.created = s.real(11);
  j.updated = s.real(12);
  j.seconds_per_iteration = s.real_or_null(13).value_or(0);
  j.robot = s.text(14);
  j.notes = s.text(15);
  j.campaign = s.text(16);
  j.step = s.text(17);
  j.tags = nlohmann::json::parse(s.text(18)).get<std::vector<std::string>>();
  return j;
}

nlohmann::json terms_json(const IterationRecord& r) {
  nlohmann::json t = nlohmann::json::object();
  for (size_t i = 0; i < r.term_names.size(); ++i)
    t[r.term_names[i]] = {{"mean", r.term_mean[i]}, {"max", r.term_max[i]}, {"min", r.term_min[i]}};
  return t;
}

nlohmann::json outcome_terms(const RolloutOutcome& o) {
  nlohmann::json t = nlohmann::json::object();
  for (const auto& [name, value] : o.reward.terms) t[name] = value;
  return t;
}

}  // namespace

const char* to_string(JobStatus s) { return kStatusNames[static_cast<int>(s)]; }

JobStatus job_status_from_string(const std::string& s) {
  for (int i = 0; i < kStatusCount; ++i)
    if (s == kStatusNames[i]) return static_cast<JobStatus>(i);
  throw std::invalid_argument("unknown job status '" + s + "'");
}

bool is_final(JobStatus s) { return s == JobStatus::done || s == JobStatus::failed || s == JobStatus::cancelled; }

JobStore::JobStore(const std::string& path, bool durable)
    : StoreTable(not_empty(path), "jobs", kSummaryColumns, summary_from, "'queued', 'running'") {
  check_own_database(db_, existed());
  open_tables(db_, kSchema, durable);
  add_later_columns(db_);
  db_.exec(kIndexes);
}

const ListSchema& job_list_schema() {
  static const ListSchema schema{
      {{"state", {"status = ?", {"queued", "running", "done", "failed", "cancelled"}}},
       {"behaviour", {"behaviour = ?", {}}},
       {"robot", {"json_extract(job, '$.robot') = ?", {}}},
       {"tag", {"id IN (SELECT job FROM job_tags WHERE tag = ?)", {}}},
       {"campaign", {"campaign = ?", {}}}},
      {{"name", "name"}, {"id", "id"}, {"state", "status"}, {"behaviour", "behaviour"},
       {"robot", "json_extract(job, '$.robot')"}, {"iteration", "iteration"}, {"iterations", "iterations"},
       {"mean_reward", "mean_reward"}, {"best_mean_reward", "best_mean_reward"},
       {"best_max_reward", "best_max_reward"}, {"created", "created"}, {"updated", "updated"},
       {"campaign", "campaign"}},
      {"name", "id", "behaviour", "notes", "campaign", "step"}};
  return schema;
}

void JobStore::create(const std::string& id, const TrainingJob& job, const nlohmann::json& submitted,
                      const JobOrigin& origin) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = unix_now();
  SqliteStatement s(db_,
                    "INSERT INTO jobs (id, seq, name, behaviour, status, submitted, job, iterations, sigma, created, "
                    "updated, campaign, step) VALUES (?, (SELECT coalesce(max(seq), 0) + 1 FROM jobs), ?, ?, 'queued', "
                    "?, ?, ?, ?, ?, ?, ?, ?)");
  s.bind(1, id).bind(2, job.name).bind(3, job.behaviour).bind(4, submitted.dump()).bind(5, to_json(job).dump());
  s.bind(6, int64_t(job.iterations)).bind(7, job.noise).bind(8, now).bind(9, now);
  s.bind(10, origin.campaign).bind(11, origin.step);
  s.run();
}

bool JobStore::annotate(const std::string& id, const JobNotes& change) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteTransaction tx(db_);
  SqliteStatement job(db_, "UPDATE jobs SET notes = coalesce(?, notes), updated = ? WHERE id = ?");
  if (change.notes) job.bind(1, *change.notes);
  else job.bind_null(1);
  job.bind(2, unix_now()).bind(3, id);
  job.run();
  if (db_.changes() != 1) return false;
  if (change.tags) {
    SqliteStatement clear(db_, "DELETE FROM job_tags WHERE job = ?");
    clear.bind(1, id);
    clear.run();
    SqliteStatement add(db_, "INSERT OR IGNORE INTO job_tags (job, tag) VALUES (?, ?)");
    for (const std::string& tag : *change.tags) {
      add.bind(1, id).bind(2, tag);
      add.run();
      add.reset();
    }
  }
  tx.commit();
  return true;
}

StoredJob JobStore::load(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_, "SELECT job, state, submitted FROM jobs WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) throw std::invalid_argument(db_.path() + ": no job '" + id + "'");
  StoredJob out;
  out.job = nlohmann::json::parse(s.text(0));
  if (!s.is_null(1)) out.state = nlohmann::json::parse(s.text(1));
  out.submitted = nlohmann::json::parse(s.text(2));
  return out;
}

void JobStore::set_status(const std::string& id, JobStatus status, const std::string& error) {
  set_status_text(id, to_string(status), error);
}

void JobStore::commit_iteration(const RunProgress& run, const IterationRecord& r, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteTransaction tx(db_);
  // The job row first: it names the job when it is gone or was already past this iteration.
  SqliteStatement job(db_,
                      "UPDATE jobs SET iteration = ?, sigma = ?, mean_reward = ?, best_mean_reward = ?, "
                      "best_max_reward = ?, state = ?, updated = ? WHERE id = ? AND iteration = ?");
  job.bind(1, int64_t(run.iteration)).bind(2, run.sigma).bind(3, r.mean);
  job.bind(4, run.best_mean_reward).bind(5, run.best_max_reward);
  job.bind(6, run.state.dump()).bind(7, unix_now()).bind(8, run.job_id).bind(9, int64_t(r.iteration));
  job.run();
  if (db_.changes() != 1)
    throw std::runtime_error(db_.path() + ": job '" + run.job_id + "' is gone or not at iteration " +
                             std::to_string(r.iteration));
  SqliteStatement it(db_,
                     "INSERT INTO iterations (job, iteration, sigma, mean, max, min, failures, terms, theta, seconds) "
                     "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  it.bind(1, run.job_id).bind(2, int64_t(r.iteration)).bind(3, r.sigma).bind(4, r.mean).bind(5, r.max).bind(6, r.min);
  it.bind(7, int64_t(r.failures)).bind(8, terms_json(r).dump()).bind(9, nlohmann::json(r.theta).dump());
  it.bind(10, seconds);
  it.run();
  SqliteStatement ro(db_, "INSERT INTO rollouts (job, iteration, k, reward, terms, failure) VALUES (?, ?, ?, ?, ?, ?)");
  for (const RolloutOutcome& o : r.outcomes) {
    ro.bind(1, run.job_id).bind(2, int64_t(r.iteration)).bind(3, int64_t(o.k)).bind(4, o.reward.total);
    ro.bind(5, outcome_terms(o).dump()).bind(6, o.failure);
    ro.run();
    ro.reset();
  }
  tx.commit();
}

void JobStore::log(const std::string& id, const JobLogLine& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteTransaction tx(db_);
  SqliteStatement add(db_,
                      "INSERT INTO job_log (job, n, time, level, text) SELECT id, (SELECT coalesce(max(n), 0) + 1 FROM "
                      "job_log WHERE job = ?1), ?2, ?3, ?4 FROM jobs WHERE id = ?1");
  add.bind(1, id).bind(2, line.time).bind(3, line.level).bind(4, line.text);
  add.run();
  SqliteStatement old(db_, "DELETE FROM job_log WHERE job = ?1 AND n <= (SELECT max(n) FROM job_log WHERE job = ?1) - ?2");
  old.bind(1, id).bind(2, int64_t(kJobLogLines));
  old.run();
  tx.commit();
}

std::vector<JobLogLine> JobStore::log_lines(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_, "SELECT time, level, text FROM job_log WHERE job = ? ORDER BY n");
  s.bind(1, id);
  std::vector<JobLogLine> out;
  while (s.step()) out.push_back({s.real(0), s.text(1), s.text(2)});
  return out;
}

nlohmann::json JobStore::curve(const std::string& id, int first_iteration) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_,
                    "SELECT iteration, sigma, mean, max, min, failures, terms, seconds FROM iterations WHERE job = ? "
                    "AND iteration >= ? ORDER BY iteration");
  s.bind(1, id).bind(2, int64_t(first_iteration));
  nlohmann::json out = nlohmann::json::array();
  while (s.step())
    out.push_back({{"iteration", s.integer(0)}, {"sigma", s.real(1)},   {"mean", s.real(2)},
                   {"max", s.real(3)},          {"min", s.real(4)},     {"failures", s.integer(5)},
                   {"terms", nlohmann::json::parse(s.text(6))}, {"seconds", s.real(7)}});
  return out;
}

nlohmann::json JobStore::rollouts(const std::string& id, int iteration) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_, "SELECT k, reward, terms, failure FROM rollouts WHERE job = ? AND iteration = ? ORDER BY k");
  s.bind(1, id).bind(2, int64_t(iteration));
  nlohmann::json out = nlohmann::json::array();
  while (s.step())
    out.push_back({{"k", s.integer(0)}, {"reward", s.real(1)}, {"terms", nlohmann::json::parse(s.text(2))},
                   {"failure", s.text(3)}});
  return out;
}

void JobStore::limit_size(int64_t bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  db_.limit_size(bytes);
}

}  // namespace locomod
