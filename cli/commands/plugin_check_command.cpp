// saycan plugin-check FILE: loads one skill plugin as every command that takes --plugins
// would, and says whether it loads and what it adds. The commands run it as a child process
// before a plugin enters their own (plugin_vetting.hpp).
#include "cli/cli.hpp"
#include "cli/world_loading.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace saycan::cli {
namespace {

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("expected one plugin file");
  const std::string file = args.positional().front();
  const auto scene = load_scene(args);
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  const std::size_t builtin = registry.size();
  std::string error;
  try {
    skills::load_plugin(file, registry, scene);
  } catch (const skills::PluginError& e) {
    error = e.what();
  }
  std::vector<std::string> added;
  for (std::size_t i = builtin; i < registry.size(); ++i) added.push_back(registry.entries()[i].skill->text());
  if (args.flag("json")) {
    nlohmann::json verdict = {{"file", file}, {"loads", error.empty()}, {"skills", added}};
    if (!error.empty()) verdict["error"] = error;
    std::cout << verdict.dump() << std::endl;
  } else if (error.empty()) {
    std::cout << file << ": loads, " << added.size() << " skills\n";
    for (const auto& text : added) std::cout << "  " << text << "\n";
  }
  // With --json the verdict carries the error: a command running the check prints its own line.
  if (!error.empty() && !args.flag("json")) std::cerr << "saycan plugin-check: " << error << "\n";
  return error.empty() ? 0 : 1;
}

}  // namespace

Command plugin_check_command() {
  return {"plugin-check",
          "load one skill plugin and say whether it loads and which skills it adds",
          "usage: saycan plugin-check FILE [--scene FILE] [--json]\n"
          "\n"
          "Loads the plugin FILE into the built-in skills of the scene, as `saycan run --plugins DIR`\n"
          "does for each plugin of a directory, and prints the skills it adds; exits 1 with the reason\n"
          "when it does not load. The commands that take a plugin directory run this first, as a child\n"
          "process, for each plugin: one whose loading crashes the child or takes more than 30 s is\n"
          "skipped, with its reason, and never enters their own process.\n",
          {kSceneOption, {"json", "", "{\"file\", \"loads\", \"skills\": [texts], \"error\"?}, and nothing on stderr"}},
          run};
}

}  // namespace saycan::cli
