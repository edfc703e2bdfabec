#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "recording_test_support.h"
#include "server/evaluation/evaluation_replay.h"

using namespace locomod;

namespace {

std::string web_folder() { return std::string(LOCOMOD_TEST_SOURCE_DIR) + "/server/evaluation/web"; }

std::string check_error(const nlohmann::json& j) {
  try {
    check_recording(j, "rec.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a recording of the recorder passes the check", "[replay]") {
  CHECK(check_error(test::short_recording()) == "");
}

TEST_CASE("a broken recording is refused naming the file and the field", "[replay]") {
  const nlohmann::json good = test::short_recording();
  nlohmann::json j = good;
  j["frames"][3]["poses"][2] = {1, 2, 3};
  CHECK_THAT(check_error(j), Catch::Contains("rec.json") && Catch::Contains("frames[3].poses[2]"));
  j = good;
  j["frames"][5]["targets"].erase(0);
  CHECK_THAT(check_error(j), Catch::Contains("frames[5].targets") && Catch::Contains("expected 18 numbers"));
  j = good;
  j["frames"][1]["contributions"][0] = nullptr;
  CHECK_THAT(check_error(j), Catch::Contains("frames[1].contributions[0]"));
  j = good;
  j["scene"]["bodies"][0]["type"] = "mesh";
  CHECK_THAT(check_error(j), Catch::Contains("scene.bodies[0].type"));
  j = good;
  j["version"] = 1;
  CHECK_THAT(check_error(j), Catch::Contains("version") && Catch::Contains("record the rollout again"));
  j = good;
  j["frames"] = nlohmann::json::array();
  CHECK_THAT(check_error(j), Catch::Contains("'frames'"));
  CHECK_THAT(check_error(nlohmann::json::array()), Catch::Contains("rec.json"));
}

TEST_CASE("the replay page inlines the recording, its trace and the scripts", "[replay]") {
  const nlohmann::json rec = test::short_recording();
  const ReplayAssets a = load_replay_assets(web_folder());
  const std::string html = render_replay_html(rec, "obstacle</script>", "a summary", a);
  CHECK_THAT(html, Catch::Contains("id=\"replay-data\"") && Catch::Contains("locomodTracePlots"));
  CHECK_THAT(html, Catch::Contains("obstacle&lt;/script&gt;"));
  // Every frame is there: the first pose of the last frame, as the recording has it.
  const std::string last_pose = rec["frames"].back()["poses"][0].dump();
  CHECK_THAT(html, Catch::Contains(last_pose));
  CHECK_THAT(html, Catch::Contains("\"trace\":"));
  for (const char* name : {"{{TITLE}}", "{{REPLAY_DATA}}", "{{THREE_IMPORT_MAP}}", "{{TRACE_JS}}", "{{TIME_CURSOR_JS}}"})
    CHECK(html.find(name) == std::string::npos);
  if (a.three_import_map.empty()) {
    WARN("three.js not installed in server/evaluation/web (npm ci): replay page without the 3-D view");
  } else {
    CHECK_THAT(html, Catch::Contains("\"three\":\"data:text/javascript;base64,"));
    CHECK_THAT(html, Catch::Contains("\"locomod/ground_grid.js\":\"data:text/javascript;base64,"));
  }
}

TEST_CASE("without three.js the replay page says how to get the 3-D view", "[replay]") {
  test::TempDir dir("replay");
  for (const char* f : {"replay_template.html", "replay.js", "trace_plots.js", "time_cursor.js"})
    std::filesystem::copy_file(web_folder() + "/" + f, dir.path() + "/" + f);
  const ReplayAssets a = load_replay_assets(dir.path());
  CHECK(a.three_import_map.empty());
  CHECK_THAT(a.three_note, Catch::Contains("No 3-D view") && Catch::Contains("npm ci"));
  const std::string html = render_replay_html(test::short_recording(0.1), "r", "", a);
  CHECK_THAT(html, Catch::Contains("No 3-D view") && Catch::Contains("{\"imports\": {}}"));
  CHECK_THROWS_WITH(load_replay_assets(dir.path() + "/none"), Catch::Contains("replay_template.html"));
}
