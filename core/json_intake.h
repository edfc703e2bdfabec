// The one way locomod reads JSON from outside: files and request bodies, bounded in size and
// nesting depth before anything is built from them, with errors that never echo raw bytes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace locomod {

/// Bounds on a JSON text. Every file locomod reads (jobs, plans, scenes, robots, weight sets,
/// controller files) is a few kB and a few levels deep; recordings are the large exception.
struct JsonLimits {
  size_t max_bytes = size_t(16) << 20;
  int max_depth = 64;
};

/// Limits for rollout recordings (`rollout --record`): long and wide, but still shallow.
inline constexpr JsonLimits kRecordingLimits{size_t(1) << 30, 64};

/// Parses `text`; throws std::runtime_error "<origin>: ..." when it is larger or deeper than
/// `limits`, not valid JSON (with line and column), or holds a number that overflows a double.
/// Messages hold only printable ASCII, so they are safe to put in any JSON answer.
nlohmann::json parse_json_text(std::string_view text, const std::string& origin, JsonLimits limits = {});

/// Reads and parses a file under the same rules; `path` names it in every error.
nlohmann::json read_json_file(const std::string& path, JsonLimits limits = {});

/// `text` cut to `max` bytes, every byte outside printable ASCII written as \xNN: what may be
/// quoted from untrusted input in a message or a log line (no forged lines, no garbled terminal).
std::string printable(std::string_view text, size_t max = 80);

}  // namespace locomod
