// A number typed by a person (a command's argument, a time on the command line): all of the
// text, finite, or nothing.
#pragma once

#include <optional>
#include <string>

namespace locomod::deploy {

/// The finite number `text` spells in full ("5", "-0.3", "1e2"); empty for "5x", "nan", "".
std::optional<double> text_number(const std::string& text);

}  // namespace locomod::deploy
