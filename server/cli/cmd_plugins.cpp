// `locomod plugins [--json] [--strict]`: which behaviour plugins loaded, their defaults, and why
// others did not.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/plugin_json.h"
#include "server/cli/commands.h"

namespace locomod::cli {

namespace {

void print_plugin(const nlohmann::json& p) {
  std::string inhibits;
  for (const auto& name : p["inhibits"]) inhibits += (inhibits.empty() ? "" : ",") + name.get<std::string>();
  std::string terms;
  for (const auto& term : p["reward"])
    terms += (terms.empty() ? "" : "\n            ") + term["term"].get<std::string>() + " = " +
             (term.contains("code") ? "(code)" : term["formula"].get<std::string>());
  std::printf("%s (%s): %s\n", p["name"].get<std::string>().c_str(),
              p["kind"].get<std::string>().c_str(), p["description"].get<std::string>().c_str());
  std::printf("  manifest  %s\n", p["manifest"].get<std::string>().c_str());
  if (p["library"].is_string()) std::printf("  library   %s\n", p["library"].get<std::string>().c_str());
  std::printf("  filter    %s\n", p["filter"].get<std::string>().c_str());
  std::printf("  training  scene %s, rollout %g s, noise sigma %g, inhibits %s\n",
              p["scene"].get<std::string>().c_str(), p["rollout_seconds"].get<double>(),
              p["noise_sigma"].get<double>(), inhibits.empty() ? "none" : inhibits.c_str());
  for (const auto& plan : p["plans"]) std::printf("  plan      %s\n", plan.get<std::string>().c_str());
  std::printf("  reward    %s\n", terms.c_str());
  std::printf("  params\n");
  for (const auto& param : p["params"]) {
    std::printf("    %-22s %-8g %s\n", param["name"].get<std::string>().c_str(),
                param["default"].get<double>(), param["doc"].get<std::string>().c_str());
  }
}

void print_listing(const nlohmann::json& listing) {
  std::string folders;
  for (const auto& folder : listing["folders"]) folders += (folders.empty() ? "" : ":") + folder.get<std::string>();
  std::printf("%zu behaviour plugins loaded from %s\n", listing["plugins"].size(), folders.c_str());
  for (const auto& plugin : listing["plugins"]) {
    std::printf("\n");
    print_plugin(plugin);
  }
  for (const auto& line : listing["diagnostics"]) {
    std::fprintf(stderr, "locomod: plugin not loaded: %s\n", line.get<std::string>().c_str());
  }
}

void run_plugins(bool json, bool strict) {
  const nlohmann::json listing = describe_registry(PluginRegistry::load_default());
  if (json)
    std::printf("%s\n", listing.dump(2).c_str());
  else
    print_listing(listing);
  const size_t problems = listing["diagnostics"].size();
  if (strict && problems > 0)
    throw std::runtime_error(std::to_string(problems) + " behaviour folder" + (problems == 1 ? "" : "s") +
                             " did not load (--strict)");
}

}  // namespace

void register_plugins(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "plugins", "List the behaviour plugins found in the build's plugin folder and in "
                 "LOCOMOD_PLUGIN_PATH (colon-separated), with their defaults; report those that "
                 "failed to load");
  auto json = std::make_shared<bool>(false);
  auto strict = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print one JSON object {folders, plugins, diagnostics}");
  cmd->add_flag("--strict", *strict, "Exit with status 1 when any behaviour folder did not load");
  cmd->callback([json, strict] { run_plugins(*json, *strict); });
}

}  // namespace locomod::cli
