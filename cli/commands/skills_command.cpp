// saycan skills: every skill the robot has in this scene, with what the affordance model
// reads of it and where it came from: built in, a plugin, or a manifest.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "cli/planner_loading.hpp"
#include "cli/plugin_vetting.hpp"
#include "cli/service_query.hpp"
#include "cli/text_table.hpp"
#include "cli/world_loading.hpp"
#include "service/message_json.hpp"
#include "service/service_client.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

namespace saycan::cli {
namespace {

nlohmann::json params_json(const skills::GoalDescriptor& goal) {
  return {{"object", goal.object ? nlohmann::json(goal.object->name) : nlohmann::json()},
          {"location", goal.location ? nlohmann::json(goal.location->name) : nlohmann::json()}};
}

void print_table(const skills::SkillRegistry& registry) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : registry.entries()) {
    const auto& goal = e.skill->goal();
    rows.push_back({e.skill->text(), e.skill->family(), goal.object ? goal.object->name : "-",
                    goal.location ? goal.location->name : "-", e.origin});
  }
  std::cout << aligned_columns({"SKILL", "FAMILY", "OBJECT", "LOCATION", "ORIGIN"}, rows);
}

// The skills the running services publish.
int run_service(const Args& args) {
  const auto robot = args.value("robot-id");
  std::map<std::string, service::SkillList> lists;
  service::ServiceClient::Handlers handlers;
  handlers.skills = [&](const service::SkillList& l) {
    if (!robot || l.robot_id == *robot) lists[l.robot_id] = l;
  };
  service::ServiceClient client(domain_of(args), security_of(args));
  await_service(
      client, [&] { return !lists.empty(); }, robot, service::ServiceClient::Clock::now() + timeout_of(args), handlers);
  settle(client, handlers);
  if (args.flag("json")) {
    nlohmann::json services = nlohmann::json::array();
    for (const auto& [id, l] : lists) services.push_back(service::to_json(l));
    std::cout << service::dumped(robot ? services.front() : nlohmann::json{{"services", services}}) << "\n";
    return 0;
  }
  for (const auto& [id, l] : lists) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& k : l.skills) rows.push_back({k.text, k.family, k.origin});
    std::cout << "robot " << id << ": " << l.skills.size() << " skills\n"
              << aligned_columns({"SKILL", "FAMILY", "ORIGIN"}, rows);
  }
  return 0;
}

// --robot is taken as by every command of the world, so that a script passes all of them the
// same world; listing the skills needs the scene alone.
int run(const Args& args) {
  if (asks_service(args)) return run_service(args);
  const auto scene = load_scene(args);
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  skills::PluginLoadReport report;
  if (const auto dir = args.value("plugins"))
    report = skills::load_plugin_directory(*dir, registry, scene, child_process_vetter(args));
  // A plugin that does not load is the plugin's problem, not the listing's: it is reported and
  // the command still succeeds with everything else.
  for (const auto& s : report.skipped) std::cerr << "saycan skills: skipped " << s.error << "\n";

  if (args.flag("json")) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& e : registry.entries()) {
      list.push_back({{"text", e.skill->text()},
                      {"family", e.skill->family()},
                      {"params", params_json(e.skill->goal())},
                      {"origin", e.origin}});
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
  return {
      "skills", "list every skill: family, parameters and origin (built-in, plugin, manifest)",
      "usage: saycan skills [--plugins DIR] [--json]\n"
      "       saycan skills --service [--robot-id ID] [--domain N] [--json]\n"
      "\n"
      "Lists the built-in skills of the scene and those that the plugin directory adds: each\n"
      "*.so in it is a skill plugin, each *.json a manifest composing skills from others.\n"
      "A plugin or manifest that fails to load is skipped with one line on stderr,\n"
      "'saycan skills: skipped FILE: reason', and the others are still listed. With --service,\n"
      "the skills each running service publishes.\n",
      join(
          {{
               kPluginsOption,
               {"json", "",
                "{\"skills\": [{\"text\", \"family\", \"params\": {\"object\", \"location\"}, \"origin\"}]}; with "
                "--service {\"services\": [{\"robot_id\", \"skills\": [{\"text\", \"family\", \"origin\"}]}]}, or that "
                "one service's object with --robot-id"},
           },
           kWorldOptions,
           kServiceQueryOptions}),
      run};
}

}  // namespace saycan::cli
