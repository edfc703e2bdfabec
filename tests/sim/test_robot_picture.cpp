#include <catch2/catch.hpp>

#include "sim/robot_picture.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

TEST_CASE("the stance picture draws both views, every leg labelled with its tags and phase, and the sensors",
          "[robot_picture]") {
  const std::string svg = stance_picture(robot_model("morf"));
  CHECK_THAT(svg, Catch::StartsWith("<svg xmlns=\"http://www.w3.org/2000/svg\"") && Catch::EndsWith("</svg>\n") &&
                      Catch::Contains("from above") && Catch::Contains("from the side") && Catch::Contains(">  IMU<") &&
                      Catch::Contains(">optic<"));
  for (const std::string label : {"0 front_left (left front, phase 0)", "2 hind_left (left hind, phase 0)",
                                  "4 middle_right (right middle, phase 0)", "5 hind_right (right hind, phase 0.5)"})
    CHECK_THAT(svg, Catch::Contains(label));
  // Six legs of three joints: three segments each from above, the left legs' again from the side.
  size_t lines = 0;
  for (size_t at = svg.find("stroke-width=\"3\""); at != std::string::npos; at = svg.find("stroke-width=\"3\"", at + 1)) ++lines;
  CHECK(lines == 6 * 3 + 3 * 3);
}

TEST_CASE("the stance picture escapes names that are not plain text", "[robot_picture]") {
  const RobotModel robot =
      load_robot_model(test::edited_robot("picture-name", "json", "\"name\": \"front_left\"", "\"name\": \"<front&left>\""));
  const std::string svg = stance_picture(robot);
  CHECK_THAT(svg, Catch::Contains("0 &lt;front&amp;left&gt; (left front") && !Catch::Contains("<front&left>"));
}
