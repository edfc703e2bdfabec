#include <catch2/catch.hpp>

#include "core/controller_file.h"
#include "core/weight_set_io.h"
#include "test_support.h"

using namespace locomod;
using locomod::test::require_error;

namespace {
// A folder with base.json, modules/obstacle.json and modules/high.json.
std::filesystem::path weights_folder(const std::string& name) {
  const auto dir = test::scratch_dir(name);
  std::filesystem::create_directories(dir / "modules");
  for (const std::string b : {"base", "obstacle", "high"}) {
    WeightSet w;
    w.behaviour = b;
    w.weights.assign(3 * kKernels, 0.01);
    write_weight_set((b == "base" ? dir / "base.json" : dir / "modules" / (b + ".json")).string(), w);
  }
  return dir;
}

const char* kGood = R"({"format": "locomod.controller", "version": 1, "base": "base.json",
  "modules": [{"weights": "modules/obstacle.json"},
              {"weights": "modules/high.json", "active": [[2.0, 5.5], [8, 9]]}]})";
}  // namespace

TEST_CASE("controller files resolve paths against their folder", "[controller_file]") {
  const auto dir = weights_folder("controller_file");
  const std::string path = (dir / "controller.json").string();
  test::write_text(path, kGood);
  const ControllerFile c = read_controller_file(path);
  CHECK(c.base_path == (dir / "base.json").string());
  REQUIRE(c.modules.size() == 2);
  CHECK(c.modules[0].weights_path == (dir / "modules" / "obstacle.json").string());
  CHECK(c.modules[0].behaviour == "obstacle");
  CHECK(c.modules[0].active_intervals_s.empty());
  CHECK(c.modules[1].behaviour == "high");
  CHECK(c.modules[1].active_intervals_s == std::vector<std::pair<double, double>>{{2.0, 5.5}, {8.0, 9.0}});

  const std::string absolute = (dir / "absolute.json").string();
  test::write_text(absolute, nlohmann::json{{"format", "locomod.controller"}, {"version", 1},
                                            {"base", (dir / "base.json").string()}, {"modules", nlohmann::json::array()}}
                                 .dump());
  CHECK(read_controller_file(absolute).base_path == (dir / "base.json").string());
}

TEST_CASE("broken controller files fail naming the file and the field", "[controller_file]") {
  const auto dir = weights_folder("controller_file_broken");
  const nlohmann::json good = nlohmann::json::parse(kGood);
  auto write = [&](const std::string& name, const std::function<void(nlohmann::json&)>& change) {
    nlohmann::json j = good;
    change(j);
    const std::string p = (dir / name).string();
    test::write_text(p, j.dump());
    return p;
  };
  const std::string version = write("version.json", [](auto& j) { j["version"] = 7; });
  require_error([&] { read_controller_file(version); }, {version, "'version'"});
  const std::string no_base = write("no_base.json", [](auto& j) { j.erase("base"); });
  require_error([&] { read_controller_file(no_base); }, {no_base, "'base'", "missing"});
  const std::string no_weights = write("no_weights.json", [](auto& j) { j["modules"][1].erase("weights"); });
  require_error([&] { read_controller_file(no_weights); }, {no_weights, "'modules[1].weights'"});
  const std::string interval = write("interval.json", [](auto& j) { j["modules"][1]["active"][1] = {9, 8}; });
  require_error([&] { read_controller_file(interval); }, {interval, "'modules[1].active[1]'"});
  const std::string shape = write("shape.json", [](auto& j) { j["modules"][1]["active"] = {1, 2}; });
  require_error([&] { read_controller_file(shape); }, {shape, "'modules[1].active[0]'"});
  const std::string twice = write("twice.json", [](auto& j) { j["modules"][1]["weights"] = "modules/obstacle.json"; });
  require_error([&] { read_controller_file(twice); }, {twice, "'modules[1].behaviour'", "twice"});
  const std::string gone = write("gone.json", [](auto& j) { j["modules"][0]["weights"] = "modules/gone.json"; });
  require_error([&] { read_controller_file(gone); }, {"gone.json", "cannot open"});
  test::write_text(dir / "modules" / "bad.json", "[1, 2]");
  const std::string bad = write("bad_ref.json", [](auto& j) { j["modules"][0]["weights"] = "modules/bad.json"; });
  require_error([&] { read_controller_file(bad); }, {(dir / "modules" / "bad.json").string(), "object"});
}
