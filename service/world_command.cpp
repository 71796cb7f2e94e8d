// saycan world: the kitchen's symbolic state, as the skills and the planner see it.
#include "service/cli.hpp"
#include "service/world_loading.hpp"
#include "sim/kitchen.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

namespace saycan::cli {
namespace {

int run(const std::vector<std::string>& words) {
  const Args args(words, {"json"}, {"robot", "scene", "seed"});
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
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "robot    " << state.robot_at.value_or("between locations") << " (" << base.x << ", " << base.y << ", "
            << std::setprecision(0) << base.theta * 180.0 / M_PI << " deg)\n";
  std::cout << "holding  " << state.holding.value_or("nothing") << "\n";
  for (const auto& [name, open] : state.drawers_open) std::cout << std::left << std::setw(9) << name << (open ? "open" : "closed") << "\n";
  std::cout << "objects\n";
  for (const auto& [name, place] : state.objects) std::cout << "  " << std::left << std::setw(17) << name << place << "\n";
  return 0;
}

}  // namespace

Command world_command() {
  return {"world", "print the kitchen's symbolic state (default or randomised)",
          "usage: saycan world [--seed S] [--json]\n"
          "\n"
          "Prints where the robot is, what it holds, the drawer's state and where every object is,\n"
          "all derived from the simulated geometry. Without --seed it is the scene as loaded; with\n"
          "--seed S it is the seeded random kitchen that data collection draws.\n"
          "\n"
          "  --seed S   randomise the kitchen with this seed\n"
          "  --json     {\"robot_at\", \"holding\", \"drawer\", \"objects\": {NAME: PLACE}, \"base\": [x, y, theta]}\n" +
              std::string(kWorldOptionsHelp),
          run};
}

}  // namespace saycan::cli
