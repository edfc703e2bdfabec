// Helpers shared by the core tests: scratch folders and expected-error checks.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace locomod::test {

/// A fresh, empty folder under the build tree for one test case.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(LOCOMOD_TEST_BINARY_DIR) / "test-scratch" / "core" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

/// Runs f, requires a std::runtime_error whose message contains every one of `parts`.
template <typename F>
void require_error(F f, std::initializer_list<std::string> parts) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    INFO("error: " << msg);
    for (const auto& p : parts) CHECK(msg.find(p) != std::string::npos);
    return;
  }
  FAIL("no error raised");
}

}  // namespace locomod::test
