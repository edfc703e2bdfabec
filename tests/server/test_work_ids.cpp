#include <catch2/catch.hpp>

#include <set>

#include "server/jobs/work_ids.h"

using namespace locomod;

TEST_CASE("work ids: each kind has its own form, and the bare ids of before stay valid for every kind", "[work_ids]") {
  std::set<std::string> seen;
  for (const IdKind kind : {IdKind::job, IdKind::eval, IdKind::campaign}) {
    const std::string id = new_id(kind);
    CHECK(id.rfind(id_prefix(kind), 0) == 0);
    CHECK(is_id(kind, id));
    seen.insert(id);
    CHECK(is_id(kind, "0123456789abcdef"));  // stored before ids had kinds
  }
  CHECK(seen.size() == 3);
  CHECK_FALSE(is_id(IdKind::job, new_id(IdKind::eval)));
  CHECK_FALSE(is_id(IdKind::eval, new_id(IdKind::campaign)));
  CHECK_FALSE(is_id(IdKind::campaign, new_id(IdKind::job)));
  const std::vector<std::string> bad = {"", "job-", "job-0123456789abcde", "job-0123456789abcdef0",
                                       "job-0123456789ABCDEF", "job-../../etc/passwd", "0123456789abcdeg"};
  for (const std::string& b : bad) CHECK_FALSE(is_id(IdKind::job, b));
}

TEST_CASE("work ids: a derived id is fixed by its text, and bare where the id it follows is bare", "[work_ids]") {
  const std::string a = derived_id(IdKind::job, "c/step", "campaign-0123456789abcdef");
  CHECK(a == derived_id(IdKind::job, "c/step", "campaign-0123456789abcdef"));
  CHECK(a != derived_id(IdKind::job, "c/other", "campaign-0123456789abcdef"));
  CHECK(a.rfind("job-", 0) == 0);
  CHECK(derived_id(IdKind::eval, "c/step", "campaign-0123456789abcdef") == "eval-" + a.substr(4));
  CHECK(derived_id(IdKind::job, "c/step", "0123456789abcdef") == a.substr(4));
  CHECK(id_kind_name(IdKind::eval) == std::string("evaluation"));
}
