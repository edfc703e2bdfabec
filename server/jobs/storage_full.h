// The error of a write refused for want of space, which the job server treats as passing:
// submissions answer 507 and running work pauses until a retry finds room (docs/server.md).
#pragma once

#include <stdexcept>

namespace locomod {

/// What a submission refused by StorageFull answers (with 507 Insufficient Storage): the details
/// name server files, which belong in the log.
constexpr const char* kStorageFullAnswer = "the server has no room to store this now (disk full); try again later";

/// SQLITE_FULL (a full disk, or the database's page cap), or a file that could not be written
/// while its file system had no room left.
class StorageFull : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace locomod
