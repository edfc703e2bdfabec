// What the three stores of locomod.db (jobs, evaluations, campaigns) do with their main table in
// the same way: one row per id, listed in order of submission (seq), with a status and an error.
#pragma once

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "server/jobs/list_query.h"
#include "server/jobs/sqlite_db.h"

namespace locomod {

/// Unix seconds now: the created and updated columns of every table.
double unix_now();

/// Sets the pragmas every store's connection runs with (WAL; every commit synced when `durable`,
/// else at checkpoints; foreign keys) and creates the store's tables.
void open_tables(SqliteDb& db, const char* schema, bool durable);

/// A store's own connection to locomod.db and the row queries of its main table, written once
/// for JobStore, EvalStore and CampaignStore. `read` turns a row of `columns` into a Row. Thread-
/// safe: every query holds mutex_, as must the stores' own.
template <class Row>
class StoreTable {
 public:
  using Reader = Row (*)(const SqliteStatement&);
  /// `unfinished` lists the statuses (SQL, e.g. "'queued', 'running'") of rows a starting server
  /// resumes.
  StoreTable(const std::string& path, std::string table, std::string columns, Reader read, std::string unfinished,
             std::string status_column = "status")
      : existed_(std::filesystem::exists(path)),
        db_(path),
        table_(std::move(table)),
        columns_(std::move(columns)),
        read_(read),
        unfinished_(std::move(unfinished)),
        status_(std::move(status_column)) {}

  std::optional<Row> get(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    SqliteStatement s(db_, "SELECT " + columns_ + " FROM " + table_ + " WHERE id = ?");
    s.bind(1, id);
    if (!s.step()) return std::nullopt;
    return read_(s);
  }

  /// Every row, oldest first.
  std::vector<Row> list() { return query(ListQuery{}).rows; }

  /// The rows `q` asks for (parse_list_query against this table's schema), with their count.
  ListPage<Row> query(const ListQuery& q) {
    std::lock_guard<std::mutex> lock(mutex_);
    ListPage<Row> out;
    SqliteStatement count(db_, "SELECT count(*) FROM " + table_ + " WHERE " + q.where);
    for (size_t i = 0; i < q.values.size(); ++i) count.bind(int(i + 1), q.values[i]);
    count.step();
    out.total = count.integer(0);
    // The page's rows found first, by what the indexes hold, and only they read whole: a sort
    // over every matching row would read each row's large columns (a job's learner state).
    SqliteStatement s(db_, "SELECT " + columns_ + " FROM " + table_ + " WHERE rowid IN (SELECT rowid FROM " + table_ +
                               " WHERE " + q.where + " ORDER BY " + q.order_by + " LIMIT ? OFFSET ?) ORDER BY " +
                               q.order_by);
    int i = 0;
    for (; i < int(q.values.size()); ++i) s.bind(i + 1, q.values[i]);
    s.bind(i + 1, q.limit).bind(i + 2, q.offset);
    while (s.step()) out.rows.push_back(read_(s));
    return out;
  }

  /// The ids of the rows not over, oldest first: what a starting server resumes.
  std::vector<std::string> unfinished() {
    std::lock_guard<std::mutex> lock(mutex_);
    SqliteStatement s(db_, "SELECT id FROM " + table_ + " WHERE " + status_ + " IN (" + unfinished_ + ") ORDER BY seq");
    std::vector<std::string> out;
    while (s.step()) out.push_back(s.text(0));
    return out;
  }

  /// Deletes the row (and what cascades from it); false when there was none.
  bool remove(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    SqliteStatement s(db_, "DELETE FROM " + table_ + " WHERE id = ?");
    s.bind(1, id);
    s.run();
    return db_.changes() == 1;
  }

 protected:
  void set_status_text(const std::string& id, const std::string& status, const std::string& error) {
    std::lock_guard<std::mutex> lock(mutex_);
    SqliteStatement s(db_, "UPDATE " + table_ + " SET " + status_ + " = ?, error = ?, updated = ? WHERE id = ?");
    s.bind(1, status).bind(2, error).bind(3, unix_now()).bind(4, id);
    s.run();
  }
  /// Whether the file was there before this store opened it.
  bool existed() const { return existed_; }

  std::mutex mutex_;  // one query at a time on db_
  const bool existed_;
  SqliteDb db_;

 private:
  const std::string table_, columns_;
  const Reader read_;
  const std::string unfinished_, status_;
};

}  // namespace locomod
