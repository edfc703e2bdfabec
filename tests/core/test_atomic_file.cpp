#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"

using namespace locomod;

TEST_CASE("write_file_atomically replaces the file and leaves no temporary behind") {
  const auto dir = std::filesystem::temp_directory_path() / "locomod_test_atomic_file";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "x.json").string();
  write_file_atomically(path, "old");
  write_file_atomically(path, "new");
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  CHECK(s.str() == "new");
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("write_file_atomically names the file it cannot write") {
  CHECK_THROWS_WITH(write_file_atomically("/nonexistent-folder/x.json", "x"), Catch::Contains("/nonexistent-folder/x.json"));
}
