#include "server/jobs/store_table.h"

#include <chrono>

namespace locomod {

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void open_tables(SqliteDb& db, const char* schema, bool durable) {
  db.exec("PRAGMA journal_mode=WAL");
  // In WAL mode NORMAL loses nothing on a process crash; FULL also syncs for power loss.
  db.exec(durable ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
  db.exec("PRAGMA foreign_keys=ON");
  db.exec(schema);
}

}  // namespace locomod
