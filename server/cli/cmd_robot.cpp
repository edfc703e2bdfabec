// `locomod robot check FILE|NAME`: loads a robot file and its URDF, describes the robot and shows
// that it stands; a broken file gets one line per problem.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "server/cli/commands.h"
#include "server/cli/option_checks.h"
#include "sim/robot_check.h"
#include "sim/robot_model.h"

namespace locomod::cli {

void register_robot(CLI::App& app) {
  CLI::App* robot = app.add_subcommand("robot", "Describe and check robot files (docs/robots.md)");
  robot->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto seconds = std::make_shared<double>(2.0);
  CLI::App* check = robot->add_subcommand(
      "check", "Load a robot file and its URDF, print legs, joints, tags, phases, sizes and feet, and stand it");
  check->add_option("robot", *file, "Robot file, or a name under robots/")->required();
  check->add_option("--seconds", *seconds, "How long the stand test lasts (default 2)")->check(finite_in(0.1, 60.0));
  check->callback([file, seconds] {
    sim::RobotModel model;
    try {
      model = sim::load_robot_model(sim::robot_file(*file));
    } catch (const sim::RobotFileError& e) {
      for (const std::string& p : e.problems()) std::fprintf(stderr, "%s\n", p.c_str());
      throw std::runtime_error(sim::robot_file(*file) + ": " + std::to_string(e.problems().size()) +
                               " problem(s), listed above");
    }
    const sim::StandTest stand = sim::stand_test(model, *seconds);
    std::printf("%s", sim::describe_robot(model, stand).c_str());
    if (!stand.stands) throw std::runtime_error(model.config.path + ": the robot does not stand in its stance");
  });
}

}  // namespace locomod::cli
