// What GET /jobs, /evals and /campaigns may be asked: filters, a text search, a sort and a page,
// read from the query string and turned into the SQL of the kind's table, so that SQLite (with
// its indexes) does the work however many rows there are.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace locomod {

/// One filter parameter: an SQL condition over the kind's table with one '?' for the value, and
/// the values it takes (empty: any).
struct ListFilter {
  std::string condition;
  std::vector<std::string> allowed;
};

/// The parameters a kind's list answers, in terms of its table: filters by name, sort keys by
/// name (an SQL expression each), and the expressions that the text search `q` looks in.
struct ListSchema {
  std::map<std::string, ListFilter> filters;
  std::map<std::string, std::string> sorts;
  std::vector<std::string> searched;
};

/// A parsed query: a WHERE clause with its values in order, an ORDER BY, and the page.
struct ListQuery {
  std::string where = "1";
  std::vector<std::string> values;
  std::string order_by = "seq";
  int64_t limit = -1;  // -1: every row
  int64_t offset = 0;
};

/// One page of a list, and how many rows the query matched in all.
template <class Row>
struct ListPage {
  std::vector<Row> rows;
  int64_t total = 0;
};

/// A bad parameter: what() names it, and says what it takes.
class BadListParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The most rows one page holds.
constexpr int64_t kMaxListLimit = 1000;

/// Reads `params` (a query string's, repeated names allowed) against `schema`: each filter holds
/// one or more values (repeated or comma-separated: any of them matches) and filters are ANDed;
/// q=TEXT keeps rows where any searched expression contains TEXT (case-insensitive for ASCII);
/// sort=KEY or sort=-KEY (descending), ties by submission order; limit (1 to kMaxListLimit) and
/// offset (from 0). No parameters: every row, oldest first. Throws BadListParameter naming the
/// first bad or unknown parameter.
ListQuery parse_list_query(const std::multimap<std::string, std::string>& params, const ListSchema& schema);

}  // namespace locomod
