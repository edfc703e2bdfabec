// Recorded rollouts of an evaluation: their file names and the plot data ("trace") the
// report and the replay page draw from a recording.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace locomod {

/// "<case>-<point>-<controller>-<seed>" with every run of characters other than letters,
/// digits and '.' in a part replaced by one '_' ("all modules", "-", "base + obstacle", 101
/// -> "all_modules-_-base_obstacle-101"), so that it is safe as a file name anywhere.
std::string recording_stem(const std::string& case_name, const std::string& point, const std::string& controller,
                           uint64_t seed);

/// What a report plots of one recording (sim::Recorder's format, version 2), about 20 samples
/// per second: {"label", "t", "joints", "targets" and "positions" ([samples] per joint),
/// "modules" (every module but the base), "contribution" ([samples] per module: sum over the
/// joints of |module's share| divided by the same sum of the base's, null while the module is
/// absent)}. Numbers are rounded to 1e-4.
nlohmann::json recording_trace(const nlohmann::json& recording, const std::string& label);

}  // namespace locomod
