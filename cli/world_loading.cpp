#include "cli/world_loading.hpp"

namespace saycan::cli {

sim::Robot load_robot(const Args& args, const std::string& option) {
  return sim::Robot::load(args.value_or(option, (sim::models_dir() / "robot" / "saycan_robot.json").string()));
}

sim::Scene load_scene(const Args& args) {
  return sim::Scene::load(args.value_or("scene", (sim::models_dir() / "scenes" / "kitchen.json").string()));
}

}  // namespace saycan::cli
