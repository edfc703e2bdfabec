#include "server/jobs/eval_store.h"

#include <stdexcept>

namespace locomod {

namespace {

const char* const kSchema = R"(
CREATE TABLE IF NOT EXISTS evals (
  id TEXT PRIMARY KEY,
  seq INTEGER NOT NULL,
  name TEXT NOT NULL,
  status TEXT NOT NULL,
  error TEXT NOT NULL DEFAULT '',
  origin TEXT NOT NULL,
  plan TEXT NOT NULL,
  work TEXT NOT NULL,
  learning TEXT NOT NULL,
  done INTEGER NOT NULL DEFAULT 0,
  total INTEGER NOT NULL,
  created REAL NOT NULL,
  updated REAL NOT NULL);
CREATE TABLE IF NOT EXISTS eval_rollouts (
  eval TEXT NOT NULL REFERENCES evals(id) ON DELETE CASCADE,
  k INTEGER NOT NULL,
  outcome TEXT NOT NULL,
  PRIMARY KEY (eval, k));
)";

const char* const kSummaryColumns = "id, name, status, error, done, total, created, updated";

EvalSummary summary_from(const SqliteStatement& s) {
  EvalSummary e;
  e.id = s.text(0);
  e.name = s.text(1);
  e.status = job_status_from_string(s.text(2));
  e.error = s.text(3);
  e.done = static_cast<int>(s.integer(4));
  e.total = static_cast<int>(s.integer(5));
  e.created = s.real(6);
  e.updated = s.real(7);
  return e;
}

}  // namespace

nlohmann::json to_json(const EvalSummary& e) {
  nlohmann::json j = {{"id", e.id},       {"name", e.name},   {"state", to_string(e.status)},
                      {"done", e.done},   {"total", e.total}, {"error", e.error},
                      {"created", e.created}, {"updated", e.updated}};
  if (e.status == JobStatus::done) {
    const std::string at = "/evals/" + e.id + "/report.";
    j["report"] = {{"html", at + "html"}, {"json", at + "json"}, {"csv", at + "csv"}};
  }
  return j;
}

EvalStore::EvalStore(const std::string& path, bool durable)
    : StoreTable(path, "evals", kSummaryColumns, summary_from, "'queued', 'running'") {
  open_tables(db_, kSchema, durable);
}

const ListSchema& eval_list_schema() {
  static const ListSchema schema{
      {{"state", {"status = ?", {"queued", "running", "done", "failed", "cancelled"}}}},
      {{"name", "name"}, {"id", "id"}, {"state", "status"}, {"done", "done"}, {"total", "total"},
       {"created", "created"}, {"updated", "updated"}},
      {"name", "id"}};
  return schema;
}

void EvalStore::create(const std::string& id, const std::string& name, const StoredEval& eval, int total) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = unix_now();
  SqliteStatement s(db_,
                    "INSERT INTO evals (id, seq, name, status, origin, plan, work, learning, total, created, updated) "
                    "VALUES (?, (SELECT coalesce(max(seq), 0) + 1 FROM evals), ?, 'queued', ?, ?, ?, ?, ?, ?, ?)");
  s.bind(1, id).bind(2, name).bind(3, eval.origin).bind(4, eval.plan.dump()).bind(5, eval.work.dump());
  s.bind(6, eval.learning.dump()).bind(7, int64_t(total)).bind(8, now).bind(9, now);
  s.run();
}

StoredEval EvalStore::load(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_, "SELECT origin, plan, work, learning FROM evals WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) throw std::invalid_argument(db_.path() + ": no evaluation '" + id + "'");
  StoredEval out{s.text(0), nlohmann::json::parse(s.text(1)), nlohmann::json::parse(s.text(2)),
                 nlohmann::json::parse(s.text(3)), {}};
  SqliteStatement r(db_, "SELECT k, outcome FROM eval_rollouts WHERE eval = ? ORDER BY k");
  r.bind(1, id);
  while (r.step()) out.outcomes[int(r.integer(0))] = rollout_outcome_from_json(nlohmann::json::parse(r.text(1)));
  return out;
}

void EvalStore::set_status(const std::string& id, JobStatus status, const std::string& error) {
  set_status_text(id, to_string(status), error);
}

void EvalStore::commit_rollouts(const std::string& id, const std::vector<RolloutOutcome>& outcomes) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteTransaction tx(db_);
  SqliteStatement r(db_, "INSERT OR IGNORE INTO eval_rollouts (eval, k, outcome) VALUES (?, ?, ?)");
  for (const RolloutOutcome& o : outcomes) {
    r.bind(1, id).bind(2, int64_t(o.k)).bind(3, to_json(o).dump());
    r.run();
    r.reset();
  }
  SqliteStatement e(db_,
                    "UPDATE evals SET done = (SELECT count(*) FROM eval_rollouts WHERE eval = ?), updated = ? "
                    "WHERE id = ?");
  e.bind(1, id).bind(2, unix_now()).bind(3, id);
  e.run();
  if (db_.changes() != 1) throw std::runtime_error(db_.path() + ": evaluation '" + id + "' is gone");
  tx.commit();
}

}  // namespace locomod
