// saycan world: the kitchen's symbolic state, as the skills and the planner see it.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "cli/service_query.hpp"
#include "cli/world_loading.hpp"
#include "service/message_json.hpp"
#include "service/service_client.hpp"
#include "sim/kitchen.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <map>

namespace saycan::cli {
namespace {

void print_world(const sim::SymbolicState& state, const sim::BasePose& base) {
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "robot    " << state.robot_at.value_or("between locations") << " (" << base.x << ", " << base.y << ", "
            << std::setprecision(0) << base.theta * 180.0 / M_PI << " deg)\n";
  std::cout << "holding  " << state.holding.value_or("nothing") << "\n";
  for (const auto& [name, open] : state.drawers_open)
    std::cout << std::left << std::setw(9) << name << (open ? "open" : "closed") << "\n";
  std::cout << "objects\n";
  for (const auto& [name, place] : state.objects)
    std::cout << "  " << std::left << std::setw(17) << name << place << "\n";
}

// The worlds the running services publish: each robot's kitchen as its last step left it.
int run_service(const Args& args) {
  const auto robot = args.value("robot-id");
  std::map<std::string, service::World> worlds;
  service::ServiceClient::Handlers handlers;
  handlers.world = [&](const service::World& w) {
    if (!robot || w.robot_id == *robot) worlds[w.robot_id] = w;
  };
  service::ServiceClient client(domain_of(args), security_of(args));
  await_service(
      client, [&] { return !worlds.empty(); }, robot, service::ServiceClient::Clock::now() + timeout_of(args),
      handlers);
  settle(client, handlers);
  if (args.flag("json")) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& [id, w] : worlds) list.push_back(service::to_json(w));
    std::cout << service::dumped(robot ? list.front() : nlohmann::json{{"services", list}}) << "\n";
    return 0;
  }
  for (const auto& [id, w] : worlds) {
    if (worlds.size() > 1 || !robot) std::cout << "robot id " << id << "\n";
    print_world(w.state, w.base);
  }
  return 0;
}

int run(const Args& args) {
  if (asks_service(args)) return run_service(args);
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  const auto seed = args.value("seed");
  sim::Kitchen kitchen(robot, scene, static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 62)));
  if (seed) kitchen.randomize();
  const auto state = kitchen.symbolic();
  const auto& base = kitchen.sim().state().base;
  if (args.flag("json")) {
    auto j = state.to_json();
    j["base"] = {base.x, base.y, base.theta};
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  print_world(state, base);
  return 0;
}

}  // namespace

Command world_command() {
  return {
      "world", "print the kitchen's symbolic state (default or randomised)",
      "usage: saycan world [--seed S] [--json]\n"
      "       saycan world --service [--robot-id ID] [--domain N] [--json]\n"
      "\n"
      "Prints where the robot is, what it holds, the drawer's state and where every object is,\n"
      "all derived from the simulated geometry. Without --seed it is the scene as loaded; with\n"
      "--seed S it is the seeded random kitchen that data collection draws. With --service it is the\n"
      "world of each running service, as its robot's last step left it.\n",
      join({{
                {"seed", "S", "randomise the kitchen with this seed"},
                {"json", "",
                 "{\"robot_at\", \"holding\", \"drawer\", \"objects\": {NAME: PLACE}, \"base\": [x, y, theta]}; with "
                 "--service each with its \"robot_id\", in {\"services\": [...]} unless --robot-id"},
            },
            kWorldOptions,
            kServiceQueryOptions}),
      run};
}

}  // namespace saycan::cli
