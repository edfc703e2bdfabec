#include "server/jobs/campaign_store.h"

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

StoredCampaign from_row(const SqliteStatement& s) {
  return {s.text(0), s.text(1), nlohmann::json::parse(s.text(2)), s.text(3), s.text(4), s.real(5), s.real(6)};
}

}  // namespace

CampaignStore::CampaignStore(const std::string& path)
    : StoreTable(path, "campaigns", kColumns, from_row, "'running'", "state") {
  open_tables(db_, kSchema, false);
}

const ListSchema& campaign_list_schema() {
  static const ListSchema schema{{{"state", {"state = ?", {"running", "done", "failed", "cancelled"}}}},
                                 {{"name", "name"}, {"id", "id"}, {"state", "state"}, {"created", "created"},
                                  {"updated", "updated"}},
                                 {"name", "id"}};
  return schema;
}

void CampaignStore::create(const std::string& id, const std::string& name, const nlohmann::json& file) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = unix_now();
  SqliteStatement s(db_,
                    "INSERT INTO campaigns (id, seq, name, file, state, created, updated) "
                    "VALUES (?, (SELECT coalesce(max(seq), 0) + 1 FROM campaigns), ?, ?, 'running', ?, ?)");
  s.bind(1, id).bind(2, name).bind(3, file.dump()).bind(4, now).bind(5, now);
  s.run();
}

void CampaignStore::set_state(const std::string& id, const std::string& state, const std::string& error) {
  set_status_text(id, state, error);
}

}  // namespace locomod
