#include <catch2/catch.hpp>

#include "server/jobs/list_query.h"
#include "server/jobs/sqlite_db.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

const ListSchema kSchema{{{"state", {"state = ?", {"queued", "done"}}}, {"kind", {"kind = ?", {}}}},
                         {{"name", "name"}, {"created", "created"}},
                         {"name", "notes"}};

ListQuery parse(std::multimap<std::string, std::string> params) { return parse_list_query(params, kSchema); }

/// The message of the BadListParameter that `params` gets, or "" when they are good.
std::string refusal(std::multimap<std::string, std::string> params) {
  try {
    parse(std::move(params));
  } catch (const BadListParameter& e) {
    return e.what();
  }
  return "";
}

/// The names a query keeps of a small table, in its order.
std::vector<std::string> names(SqliteDb& db, const ListQuery& q) {
  SqliteStatement s(db, "SELECT name FROM t WHERE " + q.where + " ORDER BY " + q.order_by + " LIMIT ? OFFSET ?");
  int i = 0;
  for (; i < int(q.values.size()); ++i) s.bind(i + 1, q.values[i]);
  s.bind(i + 1, q.limit).bind(i + 2, q.offset);
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.text(0));
  return out;
}

}  // namespace

TEST_CASE("list query: no parameters is every row in submission order", "[list_query]") {
  const ListQuery q = parse({});
  CHECK(q.where == "1");
  CHECK(q.values.empty());
  CHECK(q.order_by == "seq");
  CHECK(q.limit == -1);
  CHECK(q.offset == 0);
}

TEST_CASE("list query: filters, search, sort and page select the rows SQLite returns", "[list_query]") {
  test::TempDir dir("list-query");
  SqliteDb db(dir.path() + "/t.db");
  db.exec("CREATE TABLE t (seq INTEGER, name TEXT, state TEXT, kind TEXT, notes TEXT, created REAL);"
          "INSERT INTO t VALUES (1, 'alpha', 'done', 'a', '', 3), (2, 'beta', 'queued', 'b', 'a 100% run', 1),"
          "(3, 'gamma', 'done', 'b', '', 2), (4, 'delta', 'queued', 'a', 'gamma_ray', 4);");
  CHECK(names(db, parse({})) == std::vector<std::string>{"alpha", "beta", "gamma", "delta"});
  CHECK(names(db, parse({{"state", "done"}})) == std::vector<std::string>{"alpha", "gamma"});
  CHECK(names(db, parse({{"state", "done"}, {"kind", "b"}})) == std::vector<std::string>{"gamma"});
  // Repeated or comma-separated: any of the values.
  CHECK(names(db, parse({{"kind", "a,b"}, {"state", "queued"}})) == std::vector<std::string>{"beta", "delta"});
  CHECK(names(db, parse({{"kind", "a"}, {"kind", "b"}, {"state", "done"}})) == std::vector<std::string>{"alpha", "gamma"});
  // The search looks in every searched expression, without case; % and _ are plain characters.
  CHECK(names(db, parse({{"q", "GAMMA"}})) == std::vector<std::string>{"gamma", "delta"});
  CHECK(names(db, parse({{"q", "100%"}})) == std::vector<std::string>{"beta"});
  CHECK(names(db, parse({{"q", "a_r"}})) == std::vector<std::string>{"delta"});
  CHECK(names(db, parse({{"q", "gamma"}, {"state", "queued"}})) == std::vector<std::string>{"delta"});
  CHECK(names(db, parse({{"sort", "-created"}})) == std::vector<std::string>{"delta", "alpha", "gamma", "beta"});
  CHECK(names(db, parse({{"sort", "name"}})) == std::vector<std::string>{"alpha", "beta", "delta", "gamma"});
  CHECK(names(db, parse({{"sort", "name"}, {"limit", "2"}, {"offset", "1"}})) ==
        std::vector<std::string>{"beta", "delta"});
  CHECK(names(db, parse({{"offset", "4"}})).empty());
}

TEST_CASE("list query: a bad parameter is refused naming it and what it takes", "[list_query]") {
  CHECK(refusal({{"colour", "red"}}) ==
        "unknown parameter 'colour' (known: kind, limit, offset, q, sort, state)");
  CHECK(refusal({{"limit", "0"}}) == "parameter 'limit': a whole number from 1 to 1000, not '0'");
  CHECK(refusal({{"limit", "1001"}}).find("parameter 'limit'") == 0);
  CHECK(refusal({{"limit", "12abc"}}).find("not '12abc'") != std::string::npos);
  CHECK(refusal({{"offset", "-1"}}).find("parameter 'offset'") == 0);
  CHECK(refusal({{"offset", "99999999999999999999"}}).find("parameter 'offset'") == 0);
  CHECK(refusal({{"sort", "-colour"}}) ==
        "parameter 'sort': unknown key 'colour' (known: created, name; a leading '-' sorts descending)");
  CHECK(refusal({{"state", "done,lost"}}) == "parameter 'state': unknown value 'lost' (known: queued, done)");
  CHECK(refusal({{"kind", "a,"}}) == "parameter 'kind': an empty value");
  CHECK(refusal({{"kind", "anything"}, {"limit", "1000"}, {"offset", "0"}, {"q", ""}}).empty());
}
