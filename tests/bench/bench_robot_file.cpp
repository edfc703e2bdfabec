// The largest robot files that fit under the job server's body limit (1 MB), each built to hit
// one check late or expensively: a million-element leg array, thousands of joint groups, a
// URDF of many links. Reports how long each takes to be refused and how much the process grew
// (issue 28: < 50 ms and < 50 MB). Not a test: the numbers depend on the machine and its load.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/home.h"
#include "sim/robot_config.h"
#include "sim/robot_model.h"

namespace fs = std::filesystem;

namespace {

constexpr size_t kBodyLimit = size_t(1) << 20;

double rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// morf.json with copies of `element` put at the front of the array that opens with `array`,
/// until the file holds kBodyLimit bytes.
std::string filled(const std::string& array, const std::string& element, size_t bytes = kBodyLimit) {
  std::string text = read_text(fs::path(locomod::locomod_home()) / "robots" / "morf.json");
  std::string fill;
  while (fill.size() + element.size() + 1 + text.size() < bytes) fill += element + ",";
  text.insert(text.find(array) + array.size(), fill);
  return text;
}

void refuse(const char* what, const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  const double before = rss_mb();
  const auto start = std::chrono::steady_clock::now();
  std::string error = "accepted";
  try {
    locomod::sim::load_robot_model(file.string());
  } catch (const std::exception& e) {
    error = e.what();
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%-34s %7zu bytes  %7.1f ms  rss +%5.1f MB  %s\n", what, text.size(), ms, rss_mb() - before,
              error.substr(0, error.find('\n')).substr(0, 90).c_str());
}

}  // namespace

int main() {
  const fs::path dir = fs::temp_directory_path() / ("locomod-bench-robot-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::copy_file(fs::path(locomod::locomod_home()) / "robots" / "morf.urdf", dir / "morf.urdf");
  std::printf("robot files of the body limit (%zu bytes), refused:\n", kBodyLimit);
  refuse("legs: [{}, {}, ...]", dir / "legs.json", filled("\"legs\": [", "{}"));
  refuse("gait.phases: [0, 0, ...]", dir / "phases.json", filled("\"phases\": [", "0"));
  refuse("joint_groups: [\"g\", ...]", dir / "groups.json", filled("\"joint_groups\": [", "\"g\""));
  // Just under the robot file's own size limit (256 kB), so that the checks run.
  const size_t under = (size_t(256) << 10) - 1;
  refuse("legs: [{}, ...], 256 kB", dir / "legs.json", filled("\"legs\": [", "{}", under));
  refuse("gait.phases: [0, ...], 256 kB", dir / "phases.json", filled("\"phases\": [", "0", under));
  // A URDF of 1 MB of links, each a valid one: refused by the link count.
  std::string urdf = "<robot name=\"many\"><link name=\"body\"/>";
  for (int i = 0; urdf.size() < kBodyLimit - 200; ++i) {
    const std::string n = std::to_string(i), parent = i ? "l" + std::to_string(i - 1) : "body";
    urdf += "<link name=\"l" + n + "\"/><joint name=\"j" + n + "\" type=\"fixed\"><parent link=\"" + parent +
            "\"/><child link=\"l" + n + "\"/></joint>";
  }
  urdf += "</robot>";
  std::ofstream(dir / "many.urdf") << urdf;
  std::string json = read_text(fs::path(locomod::locomod_home()) / "robots" / "morf.json");
  json.replace(json.find("\"morf.urdf\""), 11, "\"many.urdf\"");
  refuse("URDF of 1 MB of links", dir / "many.json", json);
  fs::remove_all(dir);
  return 0;
}
