#include "server/jobs/campaign_store.h"

#include <chrono>

namespace locomod {

namespace {

const char* const kSchema = R"(
CREATE TABLE IF NOT EXISTS campaigns (
  id TEXT PRIMARY KEY,
  seq INTEGER NOT NULL,
  name TEXT NOT NULL,
  file TEXT NOT NULL,
  state TEXT NOT NULL,
  error TEXT NOT NULL DEFAULT '',
  created REAL NOT NULL,
  updated REAL NOT NULL);
)";

const char* const kColumns = "id, name, file, state, error, created, updated";

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

StoredCampaign from_row(const SqliteStatement& s) {
  return {s.text(0), s.text(1), nlohmann::json::parse(s.text(2)), s.text(3), s.text(4), s.real(5), s.real(6)};
}

}  // namespace

CampaignStore::CampaignStore(const std::string& path) : db_(path) {
  db_.exec("PRAGMA journal_mode=WAL;");
  db_.exec(kSchema);
}

void CampaignStore::create(const std::string& id, const std::string& name, const nlohmann::json& file) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = now_seconds();
  SqliteStatement s(db_,
                    "INSERT INTO campaigns (id, seq, name, file, state, created, updated) "
                    "VALUES (?, (SELECT coalesce(max(seq), 0) + 1 FROM campaigns), ?, ?, 'running', ?, ?)");
  s.bind(1, id).bind(2, name).bind(3, file.dump()).bind(4, now).bind(5, now);
  s.run();
}

std::optional<StoredCampaign> CampaignStore::get(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_, std::string("SELECT ") + kColumns + " FROM campaigns WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return from_row(s);
}

std::vector<StoredCampaign> CampaignStore::list() {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_, std::string("SELECT ") + kColumns + " FROM campaigns ORDER BY seq");
  std::vector<StoredCampaign> out;
  while (s.step()) out.push_back(from_row(s));
  return out;
}

void CampaignStore::set_state(const std::string& id, const std::string& state, const std::string& error) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_, "UPDATE campaigns SET state = ?, error = ?, updated = ? WHERE id = ?");
  s.bind(1, state).bind(2, error).bind(3, now_seconds()).bind(4, id);
  s.run();
}

bool CampaignStore::remove(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  SqliteStatement s(db_, "DELETE FROM campaigns WHERE id = ?");
  s.bind(1, id);
  s.run();
  return db_.changes() == 1;
}

}  // namespace locomod
