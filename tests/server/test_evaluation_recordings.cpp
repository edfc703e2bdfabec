#include <catch2/catch.hpp>

#include "recording_test_support.h"
#include "server/evaluation/evaluation_recordings.h"

using namespace locomod;

TEST_CASE("recording names keep letters, digits and dots and squeeze the rest into '_'", "[recordings]") {
  CHECK(recording_stem("all modules", "-", "base + obstacle", 101) == "all_modules-_-base_obstacle-101");
  CHECK(recording_stem("fault/5 s", "plate_height=0.05, x=1", "c", 7) == "fault_5_s-plate_height_0.05_x_1-c-7");
}

TEST_CASE("a trace holds targets, positions and module shares at about 20 samples per second", "[recordings]") {
  const nlohmann::json rec = test::short_recording(1.0);
  const nlohmann::json trace = recording_trace(rec, "ctl");
  CHECK(trace["label"] == "ctl");
  REQUIRE(trace["t"].size() == 20);  // 60 frames, every third
  CHECK(trace["t"][1].get<double>() == Approx(3.0 / 60).margin(1e-4));
  REQUIRE(trace["targets"].size() == 18);
  CHECK(trace["targets"][4].size() == 20);
  CHECK(trace["positions"][17].size() == 20);
  CHECK(trace["targets"][4][2].get<double>() == Approx(rec["frames"][6]["targets"][4].get<double>()).margin(1e-4));
  CHECK(trace["modules"] == nlohmann::json({"obstacle"}));
  REQUIRE(trace["contribution"].size() == 1);
  // The share is the module's summed |contribution| over the base's, at that frame.
  double module = 0, base = 0;
  for (int j = 0; j < 18; ++j) {
    module += std::abs(rec["frames"][9]["contributions"][1][j].get<double>());
    base += std::abs(rec["frames"][9]["contributions"][0][j].get<double>());
  }
  CHECK(trace["contribution"][0][3].get<double>() == Approx(module / base).margin(1e-4));
  CHECK(module > 0);
}

TEST_CASE("a module absent from a frame has no share there", "[recordings]") {
  nlohmann::json rec = test::short_recording(0.2);
  rec["frames"][0]["contributions"][1] = nullptr;
  CHECK(recording_trace(rec, "x")["contribution"][0][0].is_null());
}
