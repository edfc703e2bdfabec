// A thin RAII layer over the SQLite C API: a connection, prepared statements, transactions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace locomod {

/// One open database file. Errors are std::runtime_error naming the file and what failed;
/// StorageFull (storage_full.h) when a write found no room.
class SqliteDb {
 public:
  explicit SqliteDb(const std::string& path);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  /// Runs one or more statements without results (schema, pragmas).
  void exec(const std::string& sql);
  /// Rows changed by the last INSERT, UPDATE or DELETE.
  int changes() const;
  const std::string& path() const { return path_; }
  /// Throws, naming the file, unless SQLite finds it intact (PRAGMA quick_check): a file that is
  /// not a database, or one damaged, fails here rather than at the first query that touches it.
  void check_intact();
  /// Caps the file at about `bytes` (PRAGMA max_page_count; never below its size now), so that
  /// writes beyond fail as on a full disk; 0 lifts the cap.
  void limit_size(int64_t bytes);
  sqlite3* handle() const { return db_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

/// A prepared statement: bind by 1-based index, then step() through the rows.
class SqliteStatement {
 public:
  SqliteStatement(SqliteDb& db, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  SqliteStatement& bind(int i, const std::string& text);
  SqliteStatement& bind(int i, int64_t value);
  SqliteStatement& bind(int i, double value);
  SqliteStatement& bind_null(int i);
  /// Advances to the next row; false when there is none (the statement is done).
  bool step();
  /// Runs a statement that returns no rows.
  void run();
  /// Makes the statement ready to run again with new bindings.
  void reset();

  std::string text(int column) const;
  int64_t integer(int column) const;
  double real(int column) const;
  std::optional<double> real_or_null(int column) const;
  bool is_null(int column) const;

 private:
  SqliteDb& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// BEGIN IMMEDIATE on construction; rolls back unless commit() was called.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteDb& db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  void commit();

 private:
  SqliteDb& db_;
  bool done_ = false;
};

}  // namespace locomod
