// The one strict number parser: a number typed by a person or written in a file (a command's
// argument, a command-line option, a scene override, a URDF attribute) is all of its text,
// finite, or nothing.
#pragma once

#include <optional>
#include <string>

namespace locomod {

/// The finite number `text` spells in full ("5", "-0.3", "1e2"); empty for "5x", " 5", "nan", "inf",
/// "1e999" and "".
std::optional<double> text_number(const std::string& text);

}  // namespace locomod
