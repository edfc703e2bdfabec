#include <catch2/catch.hpp>

#include "server/jobs/store_table.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

struct Row {
  std::string id, status, error;
};

Row read_row(const SqliteStatement& s) { return {s.text(0), s.text(1), s.text(2)}; }

/// The smallest store over the shared table queries.
class ThingStore : public StoreTable<Row> {
 public:
  explicit ThingStore(const std::string& path)
      : StoreTable(path, "things", "id, status, error", read_row, "'queued', 'running'") {
    open_tables(db_, "CREATE TABLE IF NOT EXISTS things (id TEXT PRIMARY KEY, seq INTEGER NOT NULL, status TEXT "
                     "NOT NULL, error TEXT NOT NULL DEFAULT '', updated REAL NOT NULL);",
                false);
  }
  void insert(const std::string& id, int seq, const std::string& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    SqliteStatement s(db_, "INSERT INTO things (id, seq, status, updated) VALUES (?, ?, ?, 0)");
    s.bind(1, id).bind(2, int64_t(seq)).bind(3, status);
    s.run();
  }
  void set(const std::string& id, const std::string& status, const std::string& error) {
    set_status_text(id, status, error);
  }
  bool was_there() const { return existed(); }
};

}  // namespace

TEST_CASE("store table: rows by id, in order of seq, unfinished by status, status set and rows removed",
          "[store_table]") {
  test::TempDir dir("store-table");
  {
    ThingStore store(dir.path() + "/t.db");
    CHECK_FALSE(store.was_there());
    store.insert("b", 2, "queued");
    store.insert("a", 1, "running");
    store.insert("c", 3, "done");
  }
  ThingStore store(dir.path() + "/t.db");
  CHECK(store.was_there());
  CHECK(store.get("a")->status == "running");
  CHECK_FALSE(store.get("z"));
  const std::vector<Row> all = store.list();
  REQUIRE(all.size() == 3);
  CHECK(all[0].id == "a");  // by seq, not by id or insertion
  CHECK(all[2].id == "c");
  CHECK(store.unfinished() == std::vector<std::string>{"a", "b"});
  store.set("b", "failed", "why");
  CHECK(store.get("b")->error == "why");
  CHECK(store.unfinished() == std::vector<std::string>{"a"});
  CHECK(store.remove("a"));
  CHECK_FALSE(store.remove("a"));
  CHECK(store.list().size() == 2);
  CHECK(unix_now() > 1.7e9);  // Unix seconds, not a steady clock
}
