// Replacing a file so that readers see the old or the new content, never half of it.
#pragma once

#include <string>

namespace locomod {

/// Writes `text` to a unique temporary file in the target's folder, syncs it, then renames it
/// over `path`. Throws std::runtime_error naming the file; on failure the old file stays.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace locomod
