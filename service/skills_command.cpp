// saycan skills: every skill the robot has in this scene, with what the affordance model
// reads of it and where it came from: built in, a plugin, or a manifest.
#include "service/cli.hpp"
#include "service/world_loading.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

namespace saycan::cli {
namespace {

nlohmann::json params_json(const skills::GoalDescriptor& goal) {
  return {{"object", goal.object ? nlohmann::json(goal.object->name) : nlohmann::json()},
          {"location", goal.location ? nlohmann::json(goal.location->name) : nlohmann::json()}};
}

void print_table(const skills::SkillRegistry& registry) {
  const std::vector<std::string> headings = {"SKILL", "FAMILY", "OBJECT", "LOCATION", "ORIGIN"};
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : registry.entries()) {
    const auto& goal = e.skill->goal();
    rows.push_back({e.skill->text(), e.skill->family(), goal.object ? goal.object->name : "-", goal.location ? goal.location->name : "-", e.origin});
  }
  std::vector<std::size_t> widths;
  for (const auto& h : headings) widths.push_back(h.size());
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  const auto print_row = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::cout << row[c];
      if (c + 1 < row.size()) std::cout << std::string(widths[c] - row[c].size() + 2, ' ');
    }
    std::cout << "\n";
  };
  print_row(headings);
  for (const auto& row : rows) print_row(row);
}

int run(const std::vector<std::string>& words) {
  // --robot is taken as by every command of the world, so that a script passes all of them the
  // same world; listing the skills needs the scene alone.
  const Args args(words, {"json"}, {"robot", "scene", "plugins"});
  const auto scene = load_scene(args);
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  skills::PluginLoadReport report;
  if (const auto dir = args.value("plugins")) report = skills::load_plugin_directory(*dir, registry, scene);
  // A plugin that does not load is the plugin's problem, not the listing's: it is reported and
  // the command still succeeds with everything else.
  for (const auto& s : report.skipped) std::cerr << "saycan skills: skipped " << s.error << "\n";

  if (args.flag("json")) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& e : registry.entries()) {
      list.push_back({{"text", e.skill->text()}, {"family", e.skill->family()}, {"params", params_json(e.skill->goal())}, {"origin", e.origin}});
    }
    std::cout << nlohmann::json{{"skills", list}}.dump(2) << "\n";
    return 0;
  }
  print_table(registry);
  std::size_t added = 0;
  for (const auto& l : report.loaded) added += l.skills;
  std::cout << "\n" << registry.size() << " skills: " << registry.size() - added << " built-in";
  for (const auto& l : report.loaded) std::cout << ", " << l.skills << " from " << l.file.string();
  std::cout << "\n";
  return 0;
}

}  // namespace

Command skills_command() {
  return {"skills", "list every skill: family, parameters and origin (built-in, plugin, manifest)",
          "usage: saycan skills [--plugins DIR] [--json]\n"
          "\n"
          "Lists the built-in skills of the scene and those that the plugin directory adds: each\n"
          "*.so in it is a skill plugin, each *.json a manifest composing skills from others.\n"
          "A plugin or manifest that fails to load is skipped with one line on stderr,\n"
          "'saycan skills: skipped FILE: reason', and the others are still listed.\n"
          "\n"
          "  --plugins DIR   load skill plugins and manifests from DIR (e.g. build/default/plugins)\n"
          "  --json          {\"skills\": [{\"text\", \"family\", \"params\": {\"object\", \"location\"}, \"origin\"}]}\n" +
              std::string(kWorldOptionsHelp),
          run};
}

}  // namespace saycan::cli
