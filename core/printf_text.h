// Numbers in prose: the text of a printf format, for the notes and messages that mix words and
// measured numbers ("hip x +0.120 m, phase 0.500").
#pragma once

#include <string>

namespace locomod {

/// What std::snprintf writes for `format` and its arguments, whatever its length. Declared as
/// printf-like, so the compiler checks each call's arguments against its format.
std::string printf_text(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace locomod
