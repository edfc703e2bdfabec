// `locomod robot check FILE|NAME`: loads a robot file and its URDF, checks its mapping, describes
// the robot and shows that it stands; a broken file gets one line per problem. `locomod robot
// init URDF`: drafts a robot file from a URDF and says why.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "server/cli/commands.h"
#include "server/cli/option_checks.h"
#include "server/deploy/deploy_config.h"
#include "sim/robot_check.h"
#include "sim/robot_init.h"
#include "sim/robot_mapping_check.h"
#include "sim/robot_picture.h"
#include "sim/robot_model.h"

namespace locomod::cli {
namespace {

// Errors on stderr, warnings after them; returns the warnings' count, throws on an error.
int report_mapping(const sim::RobotModel& model) {
  int errors = 0, warnings = 0;
  for (const sim::MappingFinding& f : sim::check_mapping(model)) {
    std::fprintf(stderr, "%s%s\n", f.error ? "" : "warning: ", f.line(model).c_str());
    (f.error ? errors : warnings) += 1;
  }
  if (errors > 0) throw std::runtime_error(model.config.path + ": " + std::to_string(errors) + " mapping error(s), listed above");
  return warnings;
}

void register_init(CLI::App& robot) {
  auto urdf = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  CLI::App* init = robot.add_subcommand(
      "init", "Draft a robot file from a URDF: legs, tags, joint groups, signs, zeros, clamps, feet, stance, gait, "
              "servo and sensors, each with the reason; then check it");
  init->add_option("urdf", *urdf, "The robot's URDF")->required();
  init->add_option("--out", *out, "The robot file to write (default: NAME.json beside the URDF)");
  init->add_flag("--force", *force, "Overwrite --out if it exists");
  init->callback([urdf, out, force] {
    const std::string file =
        out->empty() ? (std::filesystem::path(*urdf).parent_path() / std::filesystem::path(*urdf).stem()).string() + ".json"
                     : *out;
    if (std::filesystem::exists(file) && !*force)
      throw std::runtime_error(file + ": exists; give --force to overwrite it or --out another file");
    const sim::RobotDraft draft = sim::init_robot(*urdf, file);
    std::printf("wrote %s from %s\ninferred:\n", file.c_str(), urdf->c_str());
    for (const std::string& n : draft.notes) std::printf("  %s\n", n.c_str());
    std::printf("confirm on the real robot:\n");
    for (const std::string& c : draft.confirm) std::printf("  %s\n", c.c_str());
    const int warnings = report_mapping(sim::load_robot_model(file));
    std::printf("check: %d warning(s); next: locomod robot check %s --picture stance.svg\n", warnings, file.c_str());
  });
}

}  // namespace

void register_robot(CLI::App& app) {
  CLI::App* robot = app.add_subcommand("robot", "Describe and check robot files (docs/robots.md)");
  robot->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto seconds = std::make_shared<double>(2.0);
  auto strict = std::make_shared<bool>(false);
  auto picture = std::make_shared<std::string>();
  CLI::App* check = robot->add_subcommand(
      "check", "Load a robot file and its URDF, print legs, joints, tags, phases, sizes and feet, and stand it");
  check->add_option("robot", *file, "Robot file, or a name under robots/")->required();
  check->add_option("--seconds", *seconds, "How long the stand test lasts (default 2)")->check(finite_in(0.1, 60.0));
  check->add_flag("--strict", *strict, "Fail on warnings too (a mapping that is very likely wrong)");
  check->add_option("--picture", *picture, "Draw the stance from above and from the side into this SVG file");
  check->callback([file, seconds, strict, picture] {
    sim::RobotModel model;
    try {
      model = sim::load_robot_model(sim::robot_file(*file));
    } catch (const sim::RobotFileError& e) {
      for (const std::string& p : e.problems()) std::fprintf(stderr, "%s\n", p.c_str());
      throw std::runtime_error(sim::robot_file(*file) + ": " + std::to_string(e.problems().size()) +
                               " problem(s), listed above");
    }
    deploy::read_deploy_config(model.config);  // the deploy section, as `locomod run` reads it
    if (!picture->empty()) {
      std::ofstream out(*picture);
      out << sim::stance_picture(model);
      if (!out) throw std::runtime_error(*picture + ": cannot write the picture");
    }
    const int warnings = report_mapping(model);
    const sim::StandTest stand = sim::stand_test(model, *seconds);
    std::printf("%s", sim::describe_robot(model, stand).c_str());
    if (!stand.stands) throw std::runtime_error(model.config.path + ": the robot does not stand in its stance");
    if (*strict && warnings > 0)
      throw std::runtime_error(model.config.path + ": " + std::to_string(warnings) + " warning(s), listed above (--strict)");
  });
  register_init(*robot);
}

}  // namespace locomod::cli
