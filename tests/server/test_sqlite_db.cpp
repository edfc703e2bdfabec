#include <catch2/catch.hpp>

#include <fstream>

#include "server/jobs/sqlite_db.h"
#include "server/jobs/storage_full.h"
#include "server_test_support.h"

using namespace locomod;

TEST_CASE("sqlite: statements bind and read back exact doubles, text and NULL", "[sqlite_db]") {
  test::TempDir dir("sqlite");
  SqliteDb db(dir.path() + "/t.db");
  db.exec("CREATE TABLE t (a INTEGER, b REAL, c TEXT)");
  const double x = 0.1 + 0.2;  // not representable in decimal: must survive bit for bit
  SqliteStatement ins(db, "INSERT INTO t VALUES (?, ?, ?)");
  ins.bind(1, int64_t(1) << 40).bind(2, x).bind(3, std::string("a\0b", 3));
  ins.run();
  ins.reset();
  ins.bind(1, int64_t(2)).bind_null(2).bind(3, std::string("second"));
  ins.run();
  SqliteStatement q(db, "SELECT a, b, c FROM t ORDER BY a DESC");
  REQUIRE(q.step());
  CHECK(q.integer(0) == (int64_t(1) << 40));
  CHECK(q.real(1) == x);
  CHECK(q.text(2) == std::string("a\0b", 3));
  REQUIRE(q.step());
  CHECK_FALSE(q.real_or_null(1).has_value());
  CHECK_FALSE(q.step());
}

TEST_CASE("sqlite: a transaction not committed is rolled back", "[sqlite_db]") {
  test::TempDir dir("sqlite");
  SqliteDb db(dir.path() + "/t.db");
  db.exec("CREATE TABLE t (a INTEGER PRIMARY KEY)");
  {
    SqliteTransaction tx(db);
    db.exec("INSERT INTO t VALUES (1)");
    CHECK_THROWS(db.exec("INSERT INTO t VALUES (1)"));  // duplicate key: the caller gives up
  }
  SqliteStatement n(db, "SELECT count(*) FROM t");
  REQUIRE(n.step());
  CHECK(n.integer(0) == 0);
  {
    SqliteTransaction tx(db);
    db.exec("INSERT INTO t VALUES (2)");
    tx.commit();
  }
  SqliteStatement m(db, "SELECT count(*) FROM t");
  REQUIRE(m.step());
  CHECK(m.integer(0) == 1);
}

TEST_CASE("sqlite: errors name the database file", "[sqlite_db]") {
  test::TempDir dir("sqlite");
  const std::string path = dir.path() + "/t.db";
  SqliteDb db(path);
  CHECK_THROWS_WITH(db.exec("SELECT * FROM missing"), Catch::Contains(path) && Catch::Contains("missing"));
  CHECK_THROWS_WITH(SqliteStatement(db, "NOT SQL"), Catch::Contains(path));
  CHECK_THROWS_WITH(SqliteDb(dir.path() + "/no/such/folder/x.db"), Catch::Contains("no/such/folder/x.db"));
}

TEST_CASE("sqlite: a write past the size cap is StorageFull, and lifting the cap lets it through", "[sqlite_db]") {
  test::TempDir dir("sqlite");
  SqliteDb db(dir.path() + "/t.db");
  db.exec("CREATE TABLE t (x TEXT)");
  db.limit_size(1);  // never below the size it has: full now
  SqliteStatement insert(db, "INSERT INTO t VALUES (?)");
  insert.bind(1, std::string(100000, 'x'));
  CHECK_THROWS_AS(insert.run(), StorageFull);
  CHECK_THROWS_AS(db.exec("INSERT INTO t VALUES (zeroblob(100000))"), StorageFull);
  db.limit_size(0);
  insert.reset();
  insert.bind(1, std::string(100000, 'x'));
  insert.run();
  SqliteStatement count(db, "SELECT count(*) FROM t");
  REQUIRE(count.step());
  CHECK(count.integer(0) == 1);
}

TEST_CASE("sqlite: check_intact refuses a file that is not a database, naming it", "[sqlite_db]") {
  test::TempDir dir("sqlite");
  const std::string path = dir.path() + "/t.db";
  {
    SqliteDb db(path);
    db.exec("CREATE TABLE t (x)");
    db.check_intact();
  }
  std::ofstream(path, std::ios::trunc) << std::string(8192, 'z');
  SqliteDb db(path);
  CHECK_THROWS_WITH(db.check_intact(), Catch::Contains(path) && Catch::Contains("not an intact SQLite database"));
}
